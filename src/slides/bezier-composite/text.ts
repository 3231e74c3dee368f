import { messages } from '../../i18n';

/** What the deck shows of slide `bezier-composite` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/bezier-composite/text', {
  title: 'Composing Bezier Curves',
  notes: `Two Bézier segments share the point p4: segment 1 uses p1..p4, segment 2 uses p4..p7. The curve is always continuous there, but its slope is continuous only if the control points next to the joint, p3 and p5, are collinear with it.

Set the joint to "free" and drag p3 or p5: the two arrows at p4 (the end tangent of segment 1 and the start tangent of segment 2) split apart and the curve gets a kink. Switch to "keep collinear": dragging p3 swings p5 round to the other side, the kink is gone (G1), but if the distances differ the speed still jumps. "Equal spacing" mirrors p5 and gives C1.

Ask first (the question is on screen, with three answers to pick): where must p3 and p5 be for the joint to be smooth? Then reveal the answer with the next key press (or the Reveal button).`,
});
