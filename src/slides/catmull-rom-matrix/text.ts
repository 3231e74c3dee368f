import { messages } from '../../i18n';

/** What the deck shows of slide `catmull-rom-matrix` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/catmull-rom-matrix/text', {
  title: 'Catmull-Rom Spline Matrix',
  notes: `Derived the same way as Bézier: take the Hermite matrix and feed it Hermite geometry made from the four points. P(0) = p2, P(1) = p3, P′(0) = s(p3 − p1), P′(1) = s(p4 − p2): that is the tangent matrix T(s) on screen, and Hermite times T(s) is the Catmull-Rom matrix. s is the tension; typically s = 1/2.

Drag the s slider and watch the numbers of T(s) and of the product change together, and the segment on the right tighten (small s) or swing out (large s); the faint curve is s = 1/2 for comparison. Check one entry aloud: the top-left of the product is 2·0 + (−2)·0 + 1·(−s) + 1·0 = −s. The entry buttons build the product one entry at a time, lighting the row of H and the column of T(s) it takes; pointing at an entry of the Catmull-Rom matrix lights the point p_j it multiplies.

Ask: which row of the Catmull-Rom matrix never changes with s, and why? (The last: at u = 0 only the constant row counts, and P(0) = p2 whatever s is.) And: at s = 0, what is left? (Zero tangents: the segment is a smooth step from p2 to p3 that stops at both ends.)`,
});
