import { checkPoints } from './checks';
import { hermiteCoefficients } from './curves';
import { piecewiseCubic } from './piecewise';
import type { PiecewiseCubic } from './piecewise';
import type { Point } from './types';

/** A natural spline plus the second derivatives (local u) it solved for. */
export interface NaturalSpline extends PiecewiseCubic {
  /** P'' at every point in local u; zero at both ends (natural end conditions). */
  readonly secondDerivatives: readonly Point[];
  /** Hermite tangent at every point in local u. */
  readonly tangents: readonly Point[];
}

/**
 * The natural cubic spline through `points` with uniform parameter: C2, P'' = 0 at both ends, and among
 * all C2 interpolants the one minimising ∫|P''|² (the springy wire). Solves the tridiagonal system
 * M_{i−1} + 4 M_i + M_{i+1} = 6 (p_{i+1} − 2 p_i + p_{i−1}) (Thomas algorithm).
 */
export function naturalSpline(points: readonly Point[]): NaturalSpline {
  checkPoints('naturalSpline', 'points', points, 2);
  const m = points.length;
  const dim = points[0]!.length;
  const M: number[][] = points.map(() => new Array<number>(dim).fill(0));
  const inner = m - 2;
  if (inner > 0) {
    const cp = new Float64Array(inner);
    const rhs: number[][] = [];
    for (let k = 0; k < inner; k++) {
      const i = k + 1;
      rhs.push(points[i]!.map((x, d) => 6 * (points[i + 1]![d]! - 2 * x + points[i - 1]![d]!)));
    }
    // forward sweep: diagonal 4, off-diagonals 1
    let denom = 4;
    cp[0] = 1 / denom;
    for (let d = 0; d < dim; d++) rhs[0]![d]! /= denom;
    for (let k = 1; k < inner; k++) {
      denom = 4 - cp[k - 1]!;
      cp[k] = 1 / denom;
      for (let d = 0; d < dim; d++) rhs[k]![d] = (rhs[k]![d]! - rhs[k - 1]![d]!) / denom;
    }
    for (let k = inner - 2; k >= 0; k--) {
      for (let d = 0; d < dim; d++) rhs[k]![d] = rhs[k]![d]! - cp[k]! * rhs[k + 1]![d]!;
    }
    for (let k = 0; k < inner; k++) M[k + 1] = rhs[k]!;
  }
  const tangents: number[][] = points.map(() => []);
  const segs: number[][][] = [];
  for (let i = 0; i < m - 1; i++) {
    const p = points[i]!;
    const q = points[i + 1]!;
    const t0 = p.map((x, d) => q[d]! - x - (2 * M[i]![d]! + M[i + 1]![d]!) / 6);
    const t1 = p.map((x, d) => q[d]! - x + (M[i]![d]! + 2 * M[i + 1]![d]!) / 6);
    tangents[i] = t0;
    if (i === m - 2) tangents[i + 1] = t1;
    segs.push(hermiteCoefficients(p, q, t0, t1));
  }
  return { ...piecewiseCubic(points, segs, 3), secondDerivatives: M, tangents };
}
