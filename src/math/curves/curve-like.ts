import { clamp01 } from '../checks';
import type { CurveLike, Point, Side } from '../types';

/**
 * What an adaptive rule may ask of `speed`: a Curve's derivatives are exact (rounding only), a plain
 * function's are finite differences whose rounding no refinement removes.
 */
export interface SpeedAccuracy {
  /** Absolute error of speed() from rounding, for the points seen so far; 0 for a Curve. */
  readonly noise: number;
  /** Narrowest interval worth bisecting (the difference step: a kink blurs over it); 0 for a Curve. */
  readonly resolution: number;
  /** Most speed() calls an adaptive rule should spend on one integral; Infinity for a Curve. */
  readonly budget: number;
}

/** A uniform evaluator over a Curve or a plain function of u, used by the arc-length code. */
export interface Evaluator {
  readonly dimension: number;
  /** Segment count (joints at i/segments); 1 for a plain function. */
  readonly segments: number;
  point(u: number, out: Float64Array): Float64Array;
  /** |P′(u)|, one-sided at joints. */
  speed(u: number, side: Side): number;
  accuracy(): SpeedAccuracy;
}

/** Finite-difference step of the plain-function derivative (4th-order stencils, error about 1e-11). */
const FD_STEP = 1e-3;
/** Σ|weights| / 12 of the one-sided stencil, the noisier of the two: it scales rounding into the derivative. */
const STENCIL_GAIN = 128 / 12;
/** A plain function is assumed accurate to this many ulps of its largest coordinate. */
const FUNCTION_ULPS = 4;
/** Function evaluations a plain function may spend per adaptive integral (at most 5 per speed()). */
const PLAIN_EVALUATIONS = 16000;
const CENTRAL: readonly [readonly number[], readonly number[]] = [
  [1, -8, 8, -1],
  [-2, -1, 1, 2],
];
const FORWARD: readonly [readonly number[], readonly number[]] = [
  [-25, 48, -36, 16, -3],
  [0, 1, 2, 3, 4],
];
const BACKWARD: readonly [readonly number[], readonly number[]] = [
  [25, -48, 36, -16, 3],
  [0, -1, -2, -3, -4],
];
const EXACT: SpeedAccuracy = { noise: 0, resolution: 0, budget: Infinity };

function asPoint(fn: string, p: Point, dim: number): Point {
  if (p.length !== dim)
    throw new RangeError(`${fn}: the curve function returned dimension ${p.length}, expected ${dim}`);
  return p;
}

/**
 * Wraps a Curve or a plain `(u) => Point`. For a plain function the derivative is a 4th-order finite
 * difference with step 1e-3 that only samples inside [0, 1] (one-sided stencils near the ends): accurate
 * to about 1e-10 relative for smooth functions, worse near kinks; `accuracy()` says how much worse
 * rounding makes it, so adaptive rules stop refining where only noise is left.
 */
export function evaluator(fn: string, curve: CurveLike): Evaluator {
  if (typeof curve === 'function') return plainEvaluator(fn, curve);
  if (curve === null || typeof curve !== 'object' || typeof curve.atInto !== 'function') {
    throw new TypeError(`${fn}: curve must be a Curve or a function of u`);
  }
  const c = curve;
  const dim = c.dimension;
  const g = new Float64Array(dim);
  return {
    dimension: dim,
    segments: c.segments,
    point: (u, out) => c.atInto(u, out),
    speed(u, side) {
      c.derivativeInto(u, 1, g, side);
      let sum = 0;
      for (let d = 0; d < dim; d++) sum += g[d]! * g[d]!;
      return Math.sqrt(sum);
    },
    accuracy: () => EXACT,
  };
}

function plainEvaluator(fn: string, f: (u: number) => Point): Evaluator {
  const p0 = f(0);
  if (!Array.isArray(p0) || p0.length === 0) throw new TypeError(`${fn}: curve(0) must return a point`);
  const dim = p0.length;
  const h = FD_STEP;
  const g = new Float64Array(dim);
  // largest |coordinate| seen: rounding in f is relative to it, not to the (maybe tiny) derivative
  let scale = 0;
  const at = (u: number): Point => {
    const p = asPoint(fn, f(clamp01(u)), dim);
    for (let d = 0; d < dim; d++) scale = Math.max(scale, Math.abs(p[d]!));
    return p;
  };
  return {
    dimension: dim,
    segments: 1,
    point(u, out) {
      const p = at(u);
      for (let d = 0; d < dim; d++) out[d] = p[d]!;
      return out;
    },
    speed(u) {
      const x = clamp01(u);
      const [c, offs] = x - 2 * h < 0 ? FORWARD : x + 2 * h > 1 ? BACKWARD : CENTRAL;
      g.fill(0);
      for (let k = 0; k < c.length; k++) {
        const p = at(x + offs[k]! * h);
        for (let d = 0; d < dim; d++) g[d] = g[d]! + c[k]! * p[d]!;
      }
      let sum = 0;
      for (let d = 0; d < dim; d++) sum += g[d]! * g[d]!;
      return Math.sqrt(sum) / (12 * h);
    },
    accuracy: () => ({
      noise: (FUNCTION_ULPS * Number.EPSILON * scale * Math.sqrt(dim) * STENCIL_GAIN) / h,
      resolution: h,
      budget: PLAIN_EVALUATIONS / FORWARD[0].length,
    }),
  };
}
