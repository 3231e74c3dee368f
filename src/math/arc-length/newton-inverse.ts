import { arcLength } from './arc-length';
import { checkFinite } from '../checks';
import type { Curve } from '../types';

/**
 * Parent's third way to invert arc length (Computer Animation, §3.2): solve arclength(0, u) = s for u
 * by Newton–Raphson, f(u) = arclength(0, u) − s and f′(u) = |P′(u)|, with a bisection step whenever
 * Newton would leave the bracket that still holds the root (or the speed is 0, at a cusp). Each
 * iteration integrates the curve precisely (Gauss–Legendre), so the answer is exact to rounding where
 * a table's is exact only at its rows.
 */

export interface NewtonStep {
  /** The iterate after this step. */
  readonly u: number;
  /** arclength(0, u) − s at the new iterate. */
  readonly residual: number;
  readonly kind: 'newton' | 'bisection';
}

export interface NewtonInverse {
  readonly u: number;
  /** Steps taken (0 when the start already solves it). */
  readonly iterations: number;
  readonly steps: readonly NewtonStep[];
  /** The starting guess and its residual. */
  readonly start: number;
  readonly startResidual: number;
}

export interface NewtonOptions {
  /** First guess (default s / L, the uniform-u guess); clamped to [0, 1]. */
  readonly start?: number;
  /** Stop when |residual| ≤ tolerance · max(1, L). Default 1e-13. */
  readonly tolerance?: number;
  /** At most this many steps. Default 50 (bisection alone halves 1 to 1e-15 in 50). */
  readonly maxIterations?: number;
  /** The total length L, if known (saves one integration). */
  readonly length?: number;
  /**
   * arclength(0, u) to use instead of integrating from 0 each time (e.g. exactArcLength, which
   * integrates only from the nearest precise row): the same answer, far cheaper in a loop.
   */
  readonly arcLengthTo?: (u: number) => number;
}

export function newtonArcLengthInverse(curve: Curve, s: number, options: NewtonOptions = {}): NewtonInverse {
  const fn = 'newtonArcLengthInverse';
  checkFinite(fn, 's', s);
  const L = options.length ?? arcLength(curve, 0, 1);
  const target = s > 0 ? (s < L ? s : L) : 0;
  const tol = (options.tolerance ?? 1e-13) * Math.max(1, L);
  const max = options.maxIterations ?? 50;
  const to = options.arcLengthTo ?? ((u: number) => arcLength(curve, 0, u));
  const f = (u: number): number => to(u) - target;
  const speed = new Float64Array(curve.dimension);
  let lo = 0;
  let hi = 1;
  let u = Math.min(1, Math.max(0, options.start ?? (L > 0 ? target / L : 0)));
  if (target === 0) u = 0;
  if (target === L) u = 1;
  const start = u;
  let r = f(u);
  const startResidual = r;
  const steps: NewtonStep[] = [];
  while (Math.abs(r) > tol && steps.length < max) {
    // f increases with u: the root stays between lo and hi.
    if (r > 0) hi = u;
    else lo = u;
    curve.derivativeInto(u, 1, speed);
    let v = 0;
    for (let i = 0; i < speed.length; i++) v += speed[i]! * speed[i]!;
    v = Math.sqrt(v);
    let next = v > 1e-12 ? u - r / v : NaN;
    let kind: NewtonStep['kind'] = 'newton';
    if (!(next > lo && next < hi)) {
      next = (lo + hi) / 2;
      kind = 'bisection';
    }
    if (next === u) break; // no representable progress: u is the root to rounding
    u = next;
    r = f(u);
    steps.push({ u, residual: r, kind });
    if (hi - lo < 1e-16) break;
  }
  return { u, iterations: steps.length, steps, start, startResidual };
}
