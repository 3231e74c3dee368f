import { bool, choice, points } from '../kit/schema';
import { defineSlide } from '../types';
import { attemptParams } from '../kit/exercise/params';

export default defineSlide({
  id: 'hermite',
  title: 'Hermite Curve Formation',
  notes: `A Hermite curve is one cubic per coordinate, Pₓ(u) = aₓu³ + bₓu² + cₓu + dₓ, fixed by four conditions: the two end points P(0), P(1) and the two end tangents P′(0), P′(1). Four equations, four unknowns.

Drag p1 and p2, and the arrow tips P′(0) and P′(1) (arrows drawn at a third of their length). On the right each condition is filled with the current numbers, and below it the lecture's solution for a, b, c, d. Switch between the x and y components: the same formulas, applied to each coordinate separately.

Ask: make P′(0) twice as long without turning it. What happens to the curve near p1, and which coefficients change? (The curve leaves p1 more steeply and bulges further; c changes directly, a and b compensate so that the curve still ends at p2.)`,
  params: {
    ...attemptParams(),
    p: points(
      [
        [-1.6, -0.7],
        [1.6, 0.6],
      ],
      { min: -3, max: 3, minLength: 2, maxLength: 2, label: 'p1, p2' },
    ),
    t: points(
      [
        [1.5, 3.6],
        [2.1, -2.7],
      ],
      { min: -20, max: 20, minLength: 2, maxLength: 2, label: 'P′(0), P′(1)' },
    ),
    component: choice('x', ['x', 'y'] as const, 'component'),
    ticks: bool(false, 'equal-u ticks'),
  },
});
