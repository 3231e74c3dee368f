import { checkPoints, clamp01 } from '../checks';
import { barycentricEval, barycentricEvalInto, barycentricWeights } from './lagrange';
import type { Curve, NumericArray, Point, Side } from '../types';

/** A Lagrange curve plus its knots in u. */
export interface LagrangeCurve extends Curve {
  /** u_i = i/(m − 1). */
  readonly knots: readonly number[];
  readonly points: readonly Point[];
}

/**
 * The one polynomial of degree m − 1 through all m points at u = i/(m − 1) (global control, wiggles).
 * segments is 1. Derivatives are exact: the derivative's values at the knots come from the
 * barycentric differentiation matrix, and the derivative polynomial is interpolated from them.
 */
export function lagrangeCurve(points: readonly Point[]): LagrangeCurve {
  checkPoints('lagrangeCurve', 'points', points, 2);
  const m = points.length;
  const dim = points[0]!.length;
  const knots = points.map((_, i) => i / (m - 1));
  const ys = points.map((p) => p.slice());
  const w = barycentricWeights(knots);
  // D_ij = (w_j / w_i) / (x_i − x_j), D_ii = −Σ_{j≠i} D_ij
  const D = knots.map((xi, i) => {
    const row = knots.map((xj, j) => (i === j ? 0 : w[j]! / w[i]! / (xi - xj)));
    row[i] = -row.reduce((a, b) => a + b, 0);
    return row;
  });
  const derivValues: number[][][] = [ys];
  function nodeValues(order: number): number[][] {
    while (derivValues.length <= order) {
      const prev = derivValues[derivValues.length - 1]!;
      derivValues.push(
        D.map((row) => prev[0]!.map((_, d) => row.reduce((s, dij, j) => s + dij * prev[j]![d]!, 0))),
      );
    }
    return derivValues[order]!;
  }
  function derivativeAt(u: number, order: number): number[] {
    if (!Number.isInteger(order) || order < 0)
      throw new RangeError(`derivative: order must be an integer >= 0, got ${order}`);
    if (order >= m) return new Array<number>(dim).fill(0);
    return barycentricEval(knots, w, nodeValues(order), clamp01(u));
  }
  function atInto<T extends NumericArray>(u: number, out: T, offset = 0): T {
    return barycentricEvalInto(knots, w, ys, clamp01(u), out, offset);
  }
  return {
    dimension: dim,
    segments: 1,
    degree: m - 1,
    knots,
    points: ys,
    at: (u) => barycentricEval(knots, w, ys, clamp01(u)),
    atInto,
    derivative: (u, order = 1) => derivativeAt(u, order),
    derivativeSided: (u, order, _side: Side) => derivativeAt(u, order),
    derivativeInto<T extends NumericArray>(u: number, order: number, out: T): T {
      if (!Number.isInteger(order) || order < 0)
        throw new RangeError(`derivative: order must be an integer >= 0, got ${order}`);
      if (order >= m) {
        for (let d = 0; d < dim; d++) out[d] = 0;
        return out;
      }
      return barycentricEvalInto(knots, w, nodeValues(order), clamp01(u), out); // no allocation once the order's node values exist
    },
    segmentOf: (u) => ({ index: 0, localU: clamp01(u) }),
  };
}
