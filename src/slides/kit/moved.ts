import type { Curve } from '../../math';

/** How much a curve moved between two states, compared at the same u. */
export interface Moved {
  /** Share of the samples that moved more than the threshold (0..1). */
  readonly fraction: number;
  /** Largest distance any sample moved. */
  readonly max: number;
  /** moved[i] = 1 when sample i (at u = i / (samples − 1)) moved more than the threshold. */
  readonly mask: Uint8Array;
}

/**
 * Compare two curves at `samples` equally spaced u in [0, 1]: the local- vs global-control test
 * ("does a small change affect the whole curve or just a small segment?"). Same u, since a
 * parametric curve's point u is "the same part of the curve" before and after a drag.
 */
export function movedBetween(before: Curve, after: Curve, samples: number, threshold: number): Moved {
  const n = Math.max(2, Math.floor(samples));
  const mask = new Uint8Array(n);
  const a = new Float64Array(before.dimension);
  const b = new Float64Array(after.dimension);
  let count = 0;
  let max = 0;
  for (let i = 0; i < n; i++) {
    const u = i / (n - 1);
    before.atInto(u, a);
    after.atInto(u, b);
    let d2 = 0;
    for (let k = 0; k < Math.min(a.length, b.length); k++) d2 += (b[k]! - a[k]!) ** 2;
    const d = Math.sqrt(d2);
    if (d > max) max = d;
    if (d > threshold) {
      mask[i] = 1;
      count++;
    }
  }
  return { fraction: count / n, max, mask };
}
