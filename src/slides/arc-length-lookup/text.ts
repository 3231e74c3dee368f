import { messages } from '../../i18n';

/** What the deck shows of slide `arc-length-lookup` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/arc-length-lookup/text', {
  title: 'Arc Length Reparameterization Using Lookup Table',
  notes: `Now the inverse: given an arc length, find the parametric value. The table is sorted by arc length, so a binary search finds the two rows whose arc lengths bracket s*. Then either take the entry closest to it, or take the u before and after and interpolate linearly. (The lecture's slide says "the entry closest to this u": it is the arc length s* that is compared with the table's arc lengths.)

A third way (Parent): start from the linear answer and solve arclength(0, u) = s* by Newton–Raphson, u ← u − (arclength(0, u) − s*)/|P′(u)|, bisecting whenever a step would leave the bracket. Two or three iterations reach the precise answer to 1e-12.

Press Step to walk the search: each step halves the bracket, highlighted in the table and on the curve. When it closes on two neighbouring rows, the point appears. Switch between nearest and linear; slide s* and N; drag a key.

Ask before revealing: with N = 10, how far off is the nearest row, and how much better is linear interpolation? (Nearest is off by up to half a row, a few hundredths of u; linear is typically ten times closer. Reveal to see the numbers for this s*.)`,
});
