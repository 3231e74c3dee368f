import { messages } from '../../i18n';

/** What the deck shows of slide `hermite` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/hermite/text', {
  title: 'Hermite Curve Formation',
  notes: `A Hermite curve is one cubic per coordinate, Pₓ(u) = aₓu³ + bₓu² + cₓu + dₓ, fixed by four conditions: the two end points P(0), P(1) and the two end tangents P′(0), P′(1). Four equations, four unknowns.

Drag p1 and p2, and the arrow tips P′(0) and P′(1) (arrows drawn at a third of their length). On the right each condition is filled with the current numbers, and below it the lecture's solution for a, b, c, d. Switch between the x and y components: the same formulas, applied to each coordinate separately.

Ask: make P′(0) twice as long without turning it. What happens to the curve near p1, and which coefficients change? (The curve leaves p1 more steeply and bulges further; c changes directly, a and b compensate so that the curve still ends at p2.)`,
});
