import { checkFinite, checkInteger } from '../checks';
import { lagrange } from './lagrange';
import { naturalSplineGraph } from './natural';
import { equallySpaced, largestError, runge, type LargestError } from './runge';

/** Where on Runge's bell a largest error sits: at the peak, on a flank, or out in the flat ends. */
export type BellRegion = 'peak' | 'flank' | 'ends';

/** Degree n on Runge's bell: the polynomial's and the natural spline's largest errors, compared. */
export interface RungeFit {
  readonly n: number;
  readonly lagrange: LargestError;
  readonly spline: LargestError;
  /** Where P_n's largest error is: |x| < 0.1 the peak, |x| ≥ 0.6 the flat ends (f ≤ 0.1), else a flank. */
  readonly region: BellRegion;
  /** P_n's largest error over the spline's (both on n + 1 equally spaced knots). */
  readonly ratio: number;
}

/** Where |x| sits on the bell 1/(1 + 25x²): f(0.6) = 0.1, the start of the flat ends. */
export function bellRegion(x: number): BellRegion {
  const a = Math.abs(checkFinite('bellRegion', 'x', x));
  return a < 0.1 ? 'peak' : a >= 0.6 ? 'ends' : 'flank';
}

/**
 * The lecture's experiment at degree n: P_n and the natural cubic spline through the same n + 1
 * equally spaced knots of Runge's bell, each one's largest error (largestError's 2000-sample scan) and
 * where P_n's is. At n = 2 the worst is on the flanks (x = ±0.40) and no worse than the spline's; from
 * n = 4 on, in the flat ends, and ever larger than the spline's.
 */
export function rungeFit(n: number): RungeFit {
  checkInteger('rungeFit', 'n', n, 1);
  const knots = equallySpaced(n);
  const values = knots.map(runge);
  const P = lagrange(
    knots,
    values.map((v) => [v]),
  );
  const lag = largestError(runge, (x) => P(x)[0]!);
  const spline = largestError(runge, naturalSplineGraph(knots, values));
  return {
    n,
    lagrange: lag,
    spline,
    region: bellRegion(lag.x),
    ratio: spline.error > 0 ? lag.error / spline.error : Infinity,
  };
}

/** The first degree in [from, to] whose P_n misses the bell by more than `limit` somewhere, or null. */
export function firstDegreeAbove(limit: number, from = 2, to = 12): number | null {
  checkFinite('firstDegreeAbove', 'limit', limit);
  for (let n = checkInteger('firstDegreeAbove', 'from', from, 1); n <= to; n++)
    if (rungeFit(n).lagrange.error > limit) return n;
  return null;
}
