import { messages } from '../../i18n';

/** What the deck shows of slide `curves-summary` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/curves-summary/text', {
  title: 'Splines and Other Interpolation Forms',
  notes: `A review of every curve so far, through the same seven points. Interpolating: does the curve pass through the points? Local control: does moving one point change only a few segments? Continuity at the joints, and how many points shape one segment. (Appendix B.4 of Parent has the rest.)

Toggle schemes on and off; drag one point and watch which curves change everywhere (Lagrange, natural spline) and which only nearby. Hermite here uses the Catmull-Rom tangents, so it lies exactly under the Catmull-Rom curve: the halo around it. The Bézier curve only touches p1, p4 and p7; the others are its control polygon. Click a scheme's name to go back to its slide.

Ask: which one would you give an animator, and why? (Usually Catmull-Rom: interpolating, local, C1, nothing to set but the keys; natural splines are smoother but global.)`,
});
