import { messages } from '../../i18n';

/** What the deck shows of slide `non-uniform-parameterization` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/non-uniform-parameterization/text', {
  title: 'Non-uniformity in Parametrization',
  notes: `Generally, equally spaced samples in parameter space are not equally spaced along the curve. Two copies of one curve, one clock: on the left the object moves with uniform u (u = t), on the right with uniform arc length. The dots are equal steps of time; the thick piece is what each object covers in the current step.

Press K and watch: left, the object crawls near the close keys and races through the long segment; right, it moves evenly. Drag any key (on either copy, they are the same keys) and watch the left spacing change. Below, the speed |P′(u)|: how much path one unit of u buys. Where it is above the average L, uniform u runs fast.

Ask first: in which segment does the uniform-u object run fastest, and why? (The longest one: every segment of the spline gets the same Δu = 1/4, whatever its length.) Then reveal the answer.`,
});
