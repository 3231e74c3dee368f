import { messages } from '../../i18n';

/** What the deck shows of slide `local-vs-global` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/local-vs-global/text', {
  title: 'Global vs. Local Control',
  notes: `Does a small change affect the whole curve or just a small segment? Same seven points, two curves: on the left the one Lagrange polynomial through all of them, on the right a Catmull-Rom spline, a composite curve.

Drag any point, in either panel: both panels follow. The faint line is the curve before your drag; the thick highlighted part is where the curve moved by more than the threshold, and the readout says what fraction of the curve that is. On the left it is all of it; on the right only the segments next to the point.

The question on screen first (predict, then reveal with → or the button): drag p3, which part of each curve moves? The answer draws each point's weight over u under the panels: P(u) = Σ wᵢ(u) pᵢ, so where p3's weight is zero the curve cannot move. Lagrange's weight spans the whole curve; Catmull-Rom's is exactly zero outside the four segments around the point. Move the weight slider to see the other points.

Ask: you are animating a walk and fix the foot at frame 40. Which curve would you rather the animator had? (Local control: a fix stays where you make it. That is why composite curves are the rule.)`,
});
