import { messages } from '../../i18n';

/** What the deck shows of slide `choosing-a-curve` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/choosing-a-curve/text', {
  title: 'Appropriate Space Curve',
  notes: `Four questions pick the curve for a job: must it pass through the data, or be designed by pulling on handles? How complex: the lecture's trade-off between efficiency (work per point, which grows with the degree) and flexibility (what one more point costs)? How smooth at the joints? And does a change stay local?

Step through the four aspects with the buttons; the seven points stay the same, so each comparison is on the same data. Drag points in each view: the Bézier curve only touches p1, p4 and p7; the degree-6 polynomial costs 6 multiply-adds per coordinate per point where the cubic costs 3, and one more point raises its degree where the spline just adds a segment; the joints read C0, C1, C2; and in the last view the faint curves show what moved.

The question on screen (predict, then reveal with → or the button): drag p4, which curve moves everywhere? Let the room vote, reveal, then show it in the last view.

Ask: for a camera path through given positions, which answer would you give to each of the four questions? (Interpolating, cubic, at least C1, local: Catmull-Rom is a good default.)`,
});
