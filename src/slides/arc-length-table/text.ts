import { messages } from '../../i18n';

/** What the deck shows of slide `arc-length-table` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/arc-length-table/text', {
  title: 'Finite Differences',
  notes: `Since the integral has no closed form, we approximate it: sample the curve at small intervals of the parameter, compute the distance between samples, and build a table of arc length for the curve. Each row is u and the sum of chord lengths up to it.

The straight pieces on the curve are the chords the table adds up; the table beside it is the real table, rows at u = 0, 0.1, 0.2 … for N = 10. Drag a key and the rows change. Slide N: the chords hug the curve more closely and the table's total approaches the precise length. The plot below shows, against N on log–log axes, the total length's error and where the error is felt: how far off the position of s = t lands with the linear lookup (6 cm at N = 10 on this 4.76 m path), and after one Newton–Raphson step from it (4 mm, and falling twice as steeply). The speed plot beside is exact (|P′| · du/ds · L, no difference quotient): its jumps are the table's.

Ask: the error line has slope −2. What does that mean if we double N? (The error drops four times: chords are second-order accurate. The chord sum is always a little short of the true length.)`,
});
