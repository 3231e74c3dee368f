import { bool, num as numParam, points } from '../kit/schema';
import { defineSlide } from '../types';

export default defineSlide({
  id: 'hermite-blending',
  title: 'Blending Functions of Hermite Splines',
  notes: `Each cubic Hermite spline is a linear combination of four blending functions: read Uᵀ M as one row, and the point P(u) is that row times the geometry p1, p2, p′1, p′2.

Move the u slider. On the plot, the cursor reads the four weights; on the curve, the four weighted vectors are laid tip to tail from the origin O, each in its function's colour, and they land exactly on P(u). At u = 0 only p1's weight is 1; at u = 1 only p2's. The tangent weights are zero at both ends: tangents shape the middle, never move the ends.

Ask: the first two weights always add up to 1. Why must they? (A curve must not depend on where the origin is: move every point by the same offset and the curve must move with it; tangents are differences, so their weights may add up to anything.)`,
  params: {
    u: numParam(0.35, 0, 1, 0.01, 'u'),
    ticks: bool(false, 'equal-u ticks'),
    p: points(
      [
        [-1.6, -0.9],
        [1.7, -0.3],
      ],
      { min: -3, max: 3, minLength: 2, maxLength: 2, label: 'p1, p2' },
    ),
    t: points(
      [
        [1.5, 4.2],
        [1.8, -3.6],
      ],
      { min: -20, max: 20, minLength: 2, maxLength: 2, label: 'p′1, p′2' },
    ),
  },
});
