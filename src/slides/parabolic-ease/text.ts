import { messages } from '../../i18n';

/** What the deck shows of slide `parabolic-ease` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/parabolic-ease/text', {
  title: 'Integrating to avoid the sine function',
  notes: `The sine is expensive and hard to control. Instead, choose the acceleration: constant A until t1, zero (constant velocity v0) until t2, constant deceleration after t2. Integrate once: the velocity is a trapezoid. Integrate again: s(t) is parabolic, then linear, then parabolic.

Drag t1 and t2 on the velocity plot. The trapezoid's area is the distance travelled, and it must be 1: that fixes v0 = 2/(1 + t2 − t1). Velocity must match where the phases meet, V1 = V2, so A·t1 = −D·(1 − t2): the lecture writes D as a signed acceleration, negative while slowing down.

Ask: what happens to A as t1 goes to 0? (It grows without bound: an instant start, the constant-speed jolt again.)`,
});
