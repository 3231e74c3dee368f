import { checkFinite, checkInteger, checkOrdered } from '../checks';

/**
 * Runge's example: equally spaced interpolation of a smooth bell gets worse, not better, with the degree.
 * The max error of the degree-n interpolant on [−1, 1] is 1.045 at n = 8, 1.9157 at n = 10 and about
 * doubles with every two degrees after that (59.8 at n = 20), at the flat ends.
 */

/** The lecture's "original function", Runge's bell 1/(1 + 25x²): 1 at 0, 1/26 at ±1. */
export function runge(x: number): number {
  return 1 / (1 + 25 * x * x);
}

/** n + 1 equally spaced knots a + (b − a)·i/n on [a, b] (default [−1, 1]), both ends exact. */
export function equallySpaced(n: number, a = -1, b = 1): number[] {
  const fn = 'equallySpaced';
  checkInteger(fn, 'n', n, 1);
  checkOrdered(fn, 'a', checkFinite(fn, 'a', a), 'b', checkFinite(fn, 'b', b));
  return Array.from({ length: n + 1 }, (_, i) => (i === n ? b : a + ((b - a) * i) / n));
}

/** Where |f − g| peaks: the place x, the error there and g's value (to mark it on a plot). */
export interface LargestError {
  readonly x: number;
  readonly error: number;
  readonly value: number;
}

/**
 * Where |f − g| is largest on [a, b] (default [−1, 1]), by dense sampling at samples + 1 equally spaced
 * points: fine when the wiggles are much wider than (b − a)/samples (2000 samples find the n = 10 Runge
 * maximum to about 1e-4). Of nearly equal maxima (within 1e-12, as on a symmetric bell) the first wins.
 */
export function largestError(
  f: (x: number) => number,
  g: (x: number) => number,
  samples = 2000,
  a = -1,
  b = 1,
): LargestError {
  const fn = 'largestError';
  checkInteger(fn, 'samples', samples, 1);
  checkOrdered(fn, 'a', checkFinite(fn, 'a', a), 'b', checkFinite(fn, 'b', b));
  let best: LargestError = { x: a, error: 0, value: g(a) };
  for (let i = 0; i <= samples; i++) {
    const x = i === samples ? b : a + ((b - a) * i) / samples;
    const v = g(x);
    const e = Math.abs(v - f(x));
    if (e > best.error + 1e-12) best = { x, error: e, value: v };
  }
  return best;
}
