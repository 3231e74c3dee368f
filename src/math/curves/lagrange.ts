import { checkFinite, checkPoints } from '../checks';
import { solveLinear } from '../lin-solve';
import type { NumericArray, Point } from '../types';

/** Global polynomial interpolation: one polynomial of degree n − 1 through n points. */

/** Checks knots (finite, distinct) and values (one finite point per knot, same dimension). */
export function checkKnots(fn: string, knots: readonly number[], values: readonly Point[]): void {
  if (!Array.isArray(knots)) throw new TypeError(`${fn}: knots must be an array of numbers`);
  if (knots.length < 1) throw new RangeError(`${fn}: needs at least 1 knot, got 0`);
  knots.forEach((x, i) => {
    if (typeof x !== 'number' || !Number.isFinite(x))
      throw new RangeError(`${fn}: knots[${i}] is not finite`);
  });
  const seen = new Map<number, number>();
  knots.forEach((x, i) => {
    const j = seen.get(x === 0 ? 0 : x);
    if (j !== undefined)
      throw new RangeError(`${fn}: knots[${j}] and knots[${i}] are equal (duplicate knot ${x})`);
    seen.set(x === 0 ? 0 : x, i);
  });
  checkPoints(fn, 'values', values, 1);
  if (values.length !== knots.length) {
    throw new RangeError(
      `${fn}: needs one value per knot, got ${values.length} values for ${knots.length} knots`,
    );
  }
}

/** Barycentric weights w_j = 1 / Π_{k≠j} (x_j − x_k) (second, "true" barycentric form). */
export function barycentricWeights(knots: readonly number[]): number[] {
  return knots.map((xj, j) => {
    let p = 1;
    knots.forEach((xk, k) => {
      if (k !== j) p *= xj - xk;
    });
    return 1 / p;
  });
}

/** Evaluates the barycentric form at x; exact (a copy) at a knot. */
export function barycentricEval(
  knots: readonly number[],
  w: readonly number[],
  values: readonly Point[],
  x: number,
): number[] {
  return barycentricEvalInto(knots, w, values, x, new Array<number>(values[0]!.length), 0);
}

/** Sums of barycentricEvalInto: one buffer, reused (a drag evaluates thousands of points a frame). */
let sums = new Float64Array(8);

/** barycentricEval written into `out` at `offset`, without allocating; the same arithmetic. */
export function barycentricEvalInto<T extends NumericArray>(
  knots: readonly number[],
  w: readonly number[],
  values: readonly Point[],
  x: number,
  out: T,
  offset = 0,
): T {
  const dim = values[0]!.length;
  if (sums.length < dim) sums = new Float64Array(dim);
  sums.fill(0, 0, dim);
  let den = 0;
  for (let j = 0; j < knots.length; j++) {
    const diff = x - knots[j]!;
    const c = w[j]! / diff;
    // At a knot, or so close that w/diff overflows (x within ~1e-308 of it: Infinity/Infinity would
    // be NaN), the interpolant is the knot's value to full precision.
    if (diff === 0 || !Number.isFinite(c)) {
      const v = values[j]!;
      for (let d = 0; d < dim; d++) out[offset + d] = v[d]!;
      return out;
    }
    den += c;
    const v = values[j]!;
    for (let d = 0; d < dim; d++) sums[d] = sums[d]! + c * v[d]!;
  }
  for (let d = 0; d < dim; d++) out[offset + d] = sums[d]! / den;
  return out;
}

/**
 * The interpolating polynomial through (knots[i], values[i]) as a function of x, evaluated in the
 * numerically stable barycentric form; returns values[i] exactly at x = knots[i]. Extrapolates outside.
 */
export function lagrange(knots: readonly number[], values: readonly Point[]): (x: number) => number[] {
  checkKnots('lagrange', knots, values);
  const xs = knots.slice();
  const ys = values.map((p) => p.slice());
  const w = barycentricWeights(xs);
  return (x: number) => barycentricEval(xs, w, ys, checkFinite('lagrange', 'x', x));
}

/** The Vandermonde matrix of the slide: row i is [x_i^(n−1), ..., x_i, 1] (highest power first). */
export function vandermonde(knots: readonly number[]): number[][] {
  const n = knots.length;
  return knots.map((x) => Array.from({ length: n }, (_, k) => x ** (n - 1 - k)));
}

/** Coefficients of the interpolating polynomial plus the system that produced them (for display). */
export interface LagrangeCoefficients {
  /** coefficients[d] = [a, b, c, ...] of dimension d, highest power first (x(u) = a u² + b u + c). */
  readonly coefficients: number[][];
  /** The Vandermonde matrix V of V [a b c]ᵀ = values. */
  readonly matrix: number[][];
}

/**
 * Solves the slide's linear system (n equations, n unknowns) by Gaussian elimination with partial
 * pivoting. Ill-conditioned beyond about 15 knots: for evaluation use `lagrange` instead.
 */
export function lagrangeCoefficients(
  knots: readonly number[],
  values: readonly Point[],
): LagrangeCoefficients {
  checkKnots('lagrangeCoefficients', knots, values);
  const matrix = vandermonde(knots);
  const x = solveLinear(matrix, values, 'lagrangeCoefficients');
  const dim = values[0]!.length;
  const coefficients = Array.from({ length: dim }, (_, d) => x.map((row) => row[d]!));
  return { coefficients, matrix };
}
