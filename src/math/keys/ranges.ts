import { checkFinite, checkOrdered } from '../checks';

/**
 * Avars with ranges (a rig's root position in metres, joint angles in degrees) as one point of
 * parameter space: clamp into the ranges, and map [min, max] to [−1, 1] per avar so that units weigh
 * alike in distances and arc lengths. Every interpolation of the lecture is affine invariant, so the
 * in-betweens are the same in either space.
 */

/** A closed interval [min, max]; anything with these two fields (an avar table row) will do. */
export interface ValueRange {
  readonly min: number;
  readonly max: number;
}

function checkRanges(fn: string, ranges: readonly ValueRange[]): void {
  if (!Array.isArray(ranges)) throw new TypeError(`${fn}: ranges must be an array of { min, max }`);
  for (let i = 0; i < ranges.length; i++) {
    const r = ranges[i];
    // the names of the message are built only for a bad range: a mover converts every frame
    if (r && Number.isFinite(r.min) && Number.isFinite(r.max) && r.min <= r.max) continue;
    checkFinite(fn, `ranges[${i}].min`, r?.min);
    checkFinite(fn, `ranges[${i}].max`, r!.max);
    checkOrdered(fn, `ranges[${i}].min`, r!.min, `ranges[${i}].max`, r!.max);
  }
}

/**
 * One value per range, clamped into it; a missing value counts as 0 and a non-finite one becomes the
 * middle of its range, so whatever arrives (a hand-edited permalink) is a drawable pose.
 */
export function clampToRanges(values: ArrayLike<number>, ranges: readonly ValueRange[]): number[] {
  return clampInto('clampToRanges', values, ranges, new Array<number>(ranges.length));
}

/** clampToRanges written into `out` without allocating (a mover clamps every frame); returns `out`. */
export function clampToRangesInto<T extends number[] | Float64Array>(
  values: ArrayLike<number>,
  ranges: readonly ValueRange[],
  out: T,
): T {
  return clampInto('clampToRangesInto', values, ranges, out);
}

function clampInto<T extends number[] | Float64Array>(
  fn: string,
  values: ArrayLike<number>,
  ranges: readonly ValueRange[],
  out: T,
): T {
  checkRanges(fn, ranges);
  if (out.length < ranges.length)
    throw new RangeError(`${fn}: out needs at least ${ranges.length} numbers, got ${out.length}`);
  for (let i = 0; i < ranges.length; i++) {
    const r = ranges[i]!;
    const v = values[i] ?? 0;
    out[i] = Number.isFinite(v) ? Math.min(r.max, Math.max(r.min, v)) : (r.min + r.max) / 2;
  }
  return out;
}

/** [min, max] → [−1, 1] per range, ends exact; a range of zero width maps to 0. Not clamped. */
export function rangeToUnit(values: ArrayLike<number>, ranges: readonly ValueRange[]): number[] {
  checkRanges('rangeToUnit', ranges);
  return ranges.map((r, i) => {
    const w = r.max - r.min;
    return w > 0 ? (2 * ((values[i] ?? 0) - r.min)) / w - 1 : 0;
  });
}

/** The inverse of rangeToUnit, written into `out` without allocating (a mover converts every frame). */
export function unitToRangeInto<T extends number[] | Float64Array>(
  v: ArrayLike<number>,
  ranges: readonly ValueRange[],
  out: T,
): T {
  checkRanges('unitToRangeInto', ranges);
  if (out.length < ranges.length)
    throw new RangeError(`unitToRangeInto: out needs at least ${ranges.length} numbers, got ${out.length}`);
  for (let i = 0; i < ranges.length; i++) {
    const r = ranges[i]!;
    const x = ((v[i] ?? 0) + 1) / 2;
    // (1 − x)·min + x·max rather than min + x·(max − min): exact at both ends
    out[i] = x === 0 ? r.min : x === 1 ? r.max : (1 - x) * r.min + x * r.max;
  }
  return out;
}

/** unitToRangeInto into a fresh array. */
export function unitToRange(v: ArrayLike<number>, ranges: readonly ValueRange[]): number[] {
  return unitToRangeInto(v, ranges, new Array<number>(ranges.length));
}
