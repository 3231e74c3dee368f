import { checkInteger } from '../checks';
import type { Curve, Point } from '../types';

/**
 * Each point's weight over u: the curves of the lecture are linear in their points,
 * P(u) = Σᵢ wᵢ(u) pᵢ, with weights that depend on u only (uniform knots), never on where the points
 * are. So wᵢ is the curve built through the one-dimensional "points" eᵢ (1 at i, 0 elsewhere):
 * Lagrange's wᵢ is its basis polynomial Lᵢ(u), spanning the whole curve; a Catmull-Rom wᵢ is zero
 * outside the four segments around pᵢ (exactly 0: the other segments never touch pᵢ).
 */
export function pointWeights(make: (points: readonly Point[]) => Curve, count: number): Curve[] {
  checkInteger('pointWeights', 'count', count, 2);
  return Array.from({ length: count }, (_, i) =>
    make(Array.from({ length: count }, (_, j) => [j === i ? 1 : 0])),
  );
}
