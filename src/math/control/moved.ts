import { checkFinite, checkInteger } from '../checks';
import { sampleInto } from '../sample';
import type { Curve } from '../types';

/**
 * Local versus global control, measured: sample a curve before and after a drag at the same u (a
 * parametric curve's point u is "the same part of the curve" in both states) and see how much moved.
 */

/** How much a curve moved between two states, compared at the same u. */
export interface Moved {
  /** Share of the samples that moved more than the threshold (0..1). */
  readonly fraction: number;
  /** Largest distance any sample moved. */
  readonly max: number;
  /** mask[i] = 1 when sample i (at u = i / (samples − 1)) moved more than the threshold. */
  readonly mask: Uint8Array;
}

/**
 * The curve at `samples` equally spaced u in [0, 1] (ends exact), `dimension` numbers per point, written
 * into `out` when it is big enough: a drag resamples the same curve many times, with no new buffer each time.
 */
export function sampleAtU(curve: Curve, samples: number, out?: Float64Array): Float64Array {
  checkInteger('sampleAtU', 'samples', samples, 2);
  const d = curve.dimension;
  return sampleInto(
    curve,
    samples - 1,
    out && out.length >= samples * d ? out : new Float64Array(samples * d),
    d,
  );
}

/**
 * Compares two sampled states (sampleAtU, same count and dimension) sample by sample; a sample counts as
 * moved when it moved more than `threshold`. Writes into `mask` when it is big enough.
 */
export function movedSamples(
  before: ArrayLike<number>,
  after: ArrayLike<number>,
  dimension: number,
  samples: number,
  threshold: number,
  mask?: Uint8Array,
): Moved {
  const fn = 'movedSamples';
  checkInteger(fn, 'dimension', dimension, 1);
  checkInteger(fn, 'samples', samples, 2);
  checkFinite(fn, 'threshold', threshold);
  const need = samples * dimension;
  if (before.length < need || after.length < need) {
    throw new RangeError(
      `${fn}: before and after need ${need} numbers each, got ${before.length} and ${after.length}`,
    );
  }
  const m = mask && mask.length >= samples ? mask : new Uint8Array(samples);
  let count = 0;
  let max = 0;
  for (let i = 0; i < samples; i++) {
    let d2 = 0;
    for (let k = 0; k < dimension; k++) d2 += (after[i * dimension + k]! - before[i * dimension + k]!) ** 2;
    const d = Math.sqrt(d2);
    if (d > max) max = d;
    m[i] = d > threshold ? 1 : 0;
    count += m[i]!;
  }
  return { fraction: count / samples, max, mask: m };
}

// reused by movedBetween: it runs on every move of a drag, and only its mask leaves the function
let beforeBuf: Float64Array = new Float64Array(0);
let afterBuf: Float64Array = new Float64Array(0);

/** movedSamples of two curves, each sampled at `samples` equally spaced u (sample buffers reused). */
export function movedBetween(
  before: Curve,
  after: Curve,
  samples: number,
  threshold: number,
  mask?: Uint8Array,
): Moved {
  if (before.dimension !== after.dimension) {
    throw new RangeError(
      `movedBetween: before and after need the same dimension, got ${before.dimension} and ${after.dimension}`,
    );
  }
  beforeBuf = sampleAtU(before, samples, beforeBuf);
  afterBuf = sampleAtU(after, samples, afterBuf);
  return movedSamples(beforeBuf, afterBuf, before.dimension, samples, threshold, mask);
}

/**
 * How far each segment of a composite curve moved between two states: the largest distance over
 * `samplesPerSegment` + 1 equally spaced u of segment i (u from i/segments to (i + 1)/segments, ends
 * included), one number per segment. Local control shows as zeros away from a dragged point.
 */
export function segmentsMoved(before: Curve, after: Curve, samplesPerSegment = 40): number[] {
  const fn = 'segmentsMoved';
  checkInteger(fn, 'samplesPerSegment', samplesPerSegment, 1);
  if (before.dimension !== after.dimension || before.segments !== after.segments) {
    throw new RangeError(
      `${fn}: before and after need the same dimension and segments, got ${before.dimension}/${before.segments} and ${after.dimension}/${after.segments}`,
    );
  }
  const n = after.segments;
  const a = new Float64Array(after.dimension);
  const b = new Float64Array(after.dimension);
  return Array.from({ length: n }, (_, i) => {
    let max = 0;
    for (let k = 0; k <= samplesPerSegment; k++) {
      const u = k === samplesPerSegment ? (i + 1) / n : (i + k / samplesPerSegment) / n;
      before.atInto(u, a);
      after.atInto(u, b);
      let d2 = 0;
      for (let d = 0; d < a.length; d++) d2 += (b[d]! - a[d]!) ** 2;
      if (d2 > max * max) max = Math.sqrt(d2);
    }
    return max;
  });
}
