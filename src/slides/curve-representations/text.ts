import { messages } from '../../i18n';

/** What the deck shows of slide `curve-representations` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/curve-representations/text', {
  title: 'Types of Curve Representation',
  notes: `Three ways to write the same unit circle. Explicit y = f(x) gives one output per input, so the circle needs two functions, one for each half. Implicit f(x, y) = 0 is good for testing a point. Parametric x = cos u, y = sin u generates the points in order.

Slide x in the left panel towards ±1: the two branches meet, the slope becomes infinite, and beyond ±1 there is no y at all. Drag the probe in the middle panel across the circle: the sign of f says inside, on or outside. Press Play (or K) and watch u generate the points one after another.

Ask: which form would you use to draw 100 points of the curve in order, and which to check if the mouse is on it? (Parametric to generate, implicit to test.)`,
});
