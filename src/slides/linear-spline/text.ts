import { messages } from '../../i18n';

/** What the deck shows of slide `linear-spline` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/linear-spline/text', {
  title: 'A Linear Piecewise Polynomial',
  notes: `The simplest spline: straight segments between the points. Each segment has the form P(u) = (1 − u) p1 + u p2, a vector equation: the same two weights apply to x and to y.

Move u with the slider, or press Play: the dot slides along the highlighted segment while the cursor on the plot reads the two weights, 1 − u for p1 and u for p2. Drag the points: the weights do not change, only what they weigh.

Ask: the two blending functions add up to 1 everywhere. What would go wrong if they did not? (Moving all the points together would not move the curve with them.) And: what is wrong with this curve for animation? (Corners: the velocity jumps at every point, only C0.)`,
});
