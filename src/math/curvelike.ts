import { clamp01 } from './checks';
import type { CurveLike, Point, Side } from './types';

/** A uniform evaluator over a Curve or a plain function of u, used by the arc-length code. */
export interface Evaluator {
  readonly dimension: number;
  /** Segment count (joints at i/segments); 1 for a plain function. */
  readonly segments: number;
  point(u: number, out: Float64Array): Float64Array;
  /** |P′(u)|, one-sided at joints. */
  speed(u: number, side: Side): number;
}

/** Finite-difference step of the plain-function derivative (4th-order stencils, error about 1e-11). */
const FD_STEP = 1e-3;

function asPoint(fn: string, p: Point, dim: number): Point {
  if (p.length !== dim) throw new RangeError(`${fn}: the curve function returned dimension ${p.length}, expected ${dim}`);
  return p;
}

/**
 * Wraps a Curve or a plain `(u) => Point`. For a plain function the derivative is a 4th-order finite
 * difference with step 1e-3 that only samples inside [0, 1] (one-sided stencils near the ends): accurate
 * to about 1e-10 relative for smooth functions, worse near kinks.
 */
export function evaluator(fn: string, curve: CurveLike): Evaluator {
  if (typeof curve === 'function') {
    const f = curve;
    const p0 = f(0);
    if (!Array.isArray(p0) || p0.length === 0) throw new TypeError(`${fn}: curve(0) must return a point`);
    const dim = p0.length;
    const at = (u: number): Point => asPoint(fn, f(clamp01(u)), dim);
    const h = FD_STEP;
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
        let c: number[];
        let offs: number[];
        let div: number;
        if (x - 2 * h < 0) [c, offs, div] = [[-25, 48, -36, 16, -3], [0, 1, 2, 3, 4], 12 * h];
        else if (x + 2 * h > 1) [c, offs, div] = [[25, -48, 36, -16, 3], [0, -1, -2, -3, -4], 12 * h];
        else [c, offs, div] = [[1, -8, 8, -1], [-2, -1, 1, 2], 12 * h];
        const g = new Array<number>(dim).fill(0);
        c.forEach((w, k) => {
          const p = at(x + offs[k]! * h);
          for (let d = 0; d < dim; d++) g[d] = g[d]! + w * p[d]!;
        });
        return Math.hypot(...g) / div;
      },
    };
  }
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
  };
}
