import { messages } from '../../i18n';

/** What the deck shows of slide `constant-speed` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/constant-speed/text', {
  title: 'Constant Speed Curve',
  notes: `The simplest speed curve: s(t) = t. Distance grows by the same amount every second: moving at 1 m/s if metres and seconds are the units.

Play it and watch the marks on the path: equal steps of time give equal steps along the path. Then look at the velocity plot: it jumps from 0 to 1 at t = 0 and back to 0 at t = 1. Change the number of frames: the spacing stays even.

Ask: what would a real object feel at t = 0? (An infinite acceleration, a jolt: this is why the lecture calls it too simple.)`,
});
