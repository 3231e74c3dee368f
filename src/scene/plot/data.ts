/** Small number helpers of a plot's series: what a line may draw, and a data series read between its points. */

/** A value a line can draw: NaN and ±∞ become 0, the rest is held to ±1e6 (a float32 buffer). */
export function clampFinite(v: number): number {
  return Number.isFinite(v) ? Math.max(-1e6, Math.min(1e6, v)) : 0;
}

/** Linear interpolation in the first n points of (xs, ys), xs ascending; held at the ends. */
export function interpolate(xs: Float64Array, ys: Float64Array, n: number, x: number): number {
  if (n === 0) return NaN;
  if (x <= xs[0]!) return ys[0]!;
  if (x >= xs[n - 1]!) return ys[n - 1]!;
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (xs[mid]! <= x) lo = mid;
    else hi = mid;
  }
  const f = (x - xs[lo]!) / (xs[hi]! - xs[lo]! || 1);
  return ys[lo]! + f * (ys[hi]! - ys[lo]!);
}
