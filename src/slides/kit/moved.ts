import { sampleInto, type Curve } from '../../math';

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
 * The curve at `samples` equally spaced u in [0, 1], `dimension` numbers per point, written into
 * `out` when it is big enough (a drag resamples the same curve many times: no new buffer each time).
 */
export function sampleAtU(curve: Curve, samples: number, out?: Float64Array): Float64Array {
  const n = Math.max(2, Math.floor(samples));
  const d = curve.dimension;
  return sampleInto(curve, n - 1, out && out.length >= n * d ? out : new Float64Array(n * d), d);
}

/**
 * Compare two sampled states of a curve (sampleAtU, same count and dimension), sample by sample:
 * the local- vs global-control test ("does a small change affect the whole curve or just a small
 * segment?"). Same u, since a parametric curve's point u is "the same part of the curve" before
 * and after a drag.
 */
export function movedSamples(before: Float64Array, after: Float64Array, dimension: number, samples: number, threshold: number, mask?: Uint8Array): Moved {
  const n = Math.max(2, Math.floor(samples));
  const m = mask && mask.length >= n ? mask : new Uint8Array(n);
  let count = 0;
  let max = 0;
  for (let i = 0; i < n; i++) {
    let d2 = 0;
    for (let k = 0; k < dimension; k++) d2 += (after[i * dimension + k]! - before[i * dimension + k]!) ** 2;
    const d = Math.sqrt(d2);
    if (d > max) max = d;
    m[i] = d > threshold ? 1 : 0;
    count += m[i]!;
  }
  return { fraction: count / n, max, mask: m };
}

/** movedSamples of two curves, each sampled at `samples` equally spaced u. */
export function movedBetween(before: Curve, after: Curve, samples: number, threshold: number): Moved {
  if (before.dimension !== after.dimension) throw new Error('movedBetween: the two curves need the same dimension');
  return movedSamples(sampleAtU(before, samples), sampleAtU(after, samples), before.dimension, samples, threshold);
}
