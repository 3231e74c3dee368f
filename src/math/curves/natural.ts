import { checkPoints } from '../checks';
import { hermiteCoefficients } from './curves';
import { piecewiseCubic } from './piecewise';
import type { PiecewiseCubic } from './piecewise';
import type { Point } from '../types';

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

/**
 * The natural spline through (xs[i], ys[i]) read as a graph y(x), for equally spaced increasing xs. Why
 * equal spacing: then the spline's x-coordinate is exactly linear in u (a natural spline reproduces
 * straight lines), so u = (x − x0)/(xn − x0) finds the point above x. x outside [x0, xn] is clamped.
 */
export function naturalSplineGraph(xs: readonly number[], ys: readonly number[]): (x: number) => number {
  const fn = 'naturalSplineGraph';
  if (!Array.isArray(xs) || !Array.isArray(ys))
    throw new TypeError(`${fn}: xs and ys must be arrays of numbers`);
  if (xs.length < 2) throw new RangeError(`${fn}: needs at least 2 xs, got ${xs.length}`);
  if (ys.length !== xs.length)
    throw new RangeError(`${fn}: needs one y per x, got ${ys.length} ys for ${xs.length} xs`);
  const curve = naturalSpline(xs.map((x, i) => [x, ys[i]!]));
  const x0 = xs[0]!;
  const span = xs[xs.length - 1]! - x0;
  if (!(span > 0)) throw new RangeError(`${fn}: xs must increase, got x0 = ${x0} and xn = ${x0 + span}`);
  const n = xs.length - 1;
  xs.forEach((x, i) => {
    if (Math.abs(x - (x0 + (span * i) / n)) > 1e-9 * span)
      throw new RangeError(`${fn}: xs must be equally spaced, xs[${i}] = ${x} is not`);
  });
  const p = [0, 0]; // reused: a plot reads hundreds of x per frame
  return (x) => curve.atInto((x - x0) / span, p)[1]!;
}
