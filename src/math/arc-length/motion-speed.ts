import type { Motion } from '../easing/speed';

/**
 * How the table's error is felt: the speed |dP/dt| the viewer sees. A linear table lookup makes u(s)
 * piecewise linear, so even s = t gives a speed that jumps at every row; the precise inversion holds
 * it at L. Exact (Motion.speedAt: |P′(u)| · du/ds · ds/dt), so what a plot shows is the table's error,
 * not a difference quotient's; `side` picks the row at a row boundary.
 */
export function motionSpeed(motion: Motion, t: number, side: 'left' | 'right' = 'right'): number {
  return motion.speedAt(t, side);
}

/**
 * The times just before and at (or after) the motion reaches s: bisection on the monotone sAt, to
 * 1e-15. sAt(before) < s <= sAt(after), so each lies on its own side of a row boundary at s.
 */
function timesAt(motion: Motion, s: number): [number, number] {
  let lo = 0;
  let hi = 1;
  for (let i = 0; i < 64 && hi - lo > 1e-15; i++) {
    const mid = (lo + hi) / 2;
    if (motion.sAt(mid) < s) lo = mid;
    else hi = mid;
  }
  return [lo, hi];
}

/**
 * The speed as a plot line that shows every row: per table row, its start (the speed just after the
 * row boundary), `inside` points evenly within it and its end (just before the next boundary), so a
 * jump at a boundary is a vertical step and no row falls between two samples. N·(inside + 2) points
 * for a table of N rows, times ascending.
 */
export function speedSamples(motion: Motion, inside = 1): { t: Float64Array; v: Float64Array } {
  const rows = motion.table.s;
  const n = rows.length - 1;
  const per = inside + 2;
  const t = new Float64Array(n * per);
  const v = new Float64Array(n * per);
  let start = 0;
  for (let i = 0; i < n; i++) {
    const [end, next] = i === n - 1 || !(motion.length > 0) ? [1, 1] : timesAt(motion, rows[i + 1]!);
    for (let k = 0; k < per; k++) {
      const x = k === per - 1 ? end : start + ((end - start) * k) / (per - 1);
      t[i * per + k] = x;
      v[i * per + k] = motion.speedAt(x, k === per - 1 ? 'left' : 'right');
    }
    start = next;
  }
  return { t, v };
}

/** The largest distance between two motions' points over `samples` + 1 equal times (position error). */
export function largestPositionGap(a: Motion, b: Motion, samples = 400): number {
  let worst = 0;
  for (let k = 0; k <= samples; k++) {
    const p = a(k / samples);
    const q = b(k / samples);
    let d = 0;
    for (let i = 0; i < p.length; i++) d += (q[i]! - p[i]!) ** 2;
    worst = Math.max(worst, Math.sqrt(d));
  }
  return worst;
}
