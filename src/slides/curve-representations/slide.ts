import { int, num, points } from '../kit/schema';
import { defineSlide } from '../types';

export default defineSlide({
  id: 'curve-representations',
  title: 'Types of Curve Representation',
  notes: `Three ways to write the same unit circle. Explicit y = f(x) gives one output per input, so the circle needs two functions, one for each half. Implicit f(x, y) = 0 is good for testing a point. Parametric x = cos u, y = sin u generates the points in order.

Slide x in the left panel towards ±1: the two branches meet, the slope becomes infinite, and beyond ±1 there is no y at all. Drag the probe in the middle panel across the circle: the sign of f says inside, on or outside. Press Play (or K) and watch u generate the points one after another.

Ask: which form would you use to draw 100 points of the curve in order, and which to check if the mouse is on it? (Parametric to generate, implicit to test.)`,
  params: {
    x: num(0.6, -1.3, 1.3, 0.01, 'explicit x'),
    probe: points([[0.55, 0.45]], { min: -1.4, max: 1.4, minLength: 1, maxLength: 1, label: 'probe point' }),
    n: int(16, 4, 48, 'points generated per turn'),
  },
});
