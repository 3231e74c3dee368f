import { messages } from '../../i18n';

/** What the deck shows of slide `lagrange-wiggle` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/lagrange-wiggle/text', {
  title: 'Interpolating Data with a High-Degree Polynomial is Bad!',
  notes: `The black curve is the original function, flat near both ends. We sample it at equally spaced knots and interpolate two ways: one polynomial through all of them (Lagrange, left) and a natural cubic spline, many small cubics (right). Same knots, same axes.

First show only the knots and the spline, and ask the room the question on screen: where does P8 go wrong? (pick an answer). Then press → (or Reveal) to show P8: it wiggles in the flat region and overshoots near the ends (the blue bar marks its largest error), and the lecture's small multiples P2, P4, P6, P8 appear under the two plots, each with its error. The answer text follows the degree: at n = 2 the worst error is on the bell's flanks (x = ±0.40) and no worse than the spline's; from n = 4 on it moves out to the flat ends and grows. Drag the degree slider from 2 to 12: the polynomial gets worse, not better, near the ends, while the spline's error shrinks.

Ask: more data made the polynomial worse. Why? (Every knot affects the whole polynomial: nonlocal. High degree means room to wiggle.) This is why we move to splines.`,
});
