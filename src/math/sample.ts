import { checkInteger } from './checks';
import type { Curve, NumericArray } from './types';

/** n + 1 points of the curve at u = i/n (ends exact), as fresh arrays. */
export function sampleCurve(curve: Curve, n: number): number[][] {
  checkInteger('sampleCurve', 'n', n, 1);
  const out: number[][] = [];
  for (let i = 0; i <= n; i++) out.push(curve.at(i / n));
  return out;
}

const scratch: number[] = [];

/**
 * Fills `out` with n + 1 samples at u = i/n, `stride` numbers per sample: the first min(dimension, stride)
 * coordinates, missing ones 0 (a 2-D curve into an xyz vertex buffer). No allocation; returns `out`.
 */
export function sampleInto<T extends Float32Array | Float64Array>(
  curve: Curve,
  n: number,
  out: T,
  stride = 3,
): T {
  checkInteger('sampleInto', 'n', n, 1);
  checkInteger('sampleInto', 'stride', stride, 1);
  if (out.length < (n + 1) * stride) {
    throw new RangeError(`sampleInto: out needs at least ${(n + 1) * stride} numbers, got ${out.length}`);
  }
  const dim = curve.dimension;
  const copy = Math.min(dim, stride);
  for (let i = 0; i <= n; i++) {
    const base = i * stride;
    if (dim <= stride) {
      curve.atInto(i / n, out as NumericArray, base);
    } else {
      curve.atInto(i / n, scratch, 0);
      for (let d = 0; d < copy; d++) out[base + d] = scratch[d]!;
    }
    for (let d = dim; d < stride; d++) out[base + d] = 0;
  }
  return out;
}
