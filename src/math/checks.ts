import type { Point } from './types';

/** Shared input checks: every message names the function, the argument and the rule. */

/** Throws unless `points` is an array of at least `min` points of equal dimension with finite coordinates. */
export function checkPoints(fn: string, name: string, points: unknown, min: number): readonly Point[] {
  if (!Array.isArray(points)) throw new TypeError(`${fn}: ${name} must be an array of points`);
  if (points.length < min) {
    throw new RangeError(`${fn}: needs at least ${min} ${name}, got ${points.length}`);
  }
  let dim = -1;
  for (let i = 0; i < points.length; i++) {
    const p: unknown = points[i];
    if (!Array.isArray(p) && !ArrayBuffer.isView(p)) {
      throw new TypeError(`${fn}: ${name}[${i}] is not an array of numbers`);
    }
    const q = p as ArrayLike<unknown>;
    if (q.length === 0) throw new RangeError(`${fn}: ${name}[${i}] has no coordinates`);
    if (dim === -1) dim = q.length;
    else if (q.length !== dim) {
      throw new RangeError(`${fn}: ${name}[${i}] has dimension ${q.length}, expected ${dim} like ${name}[0]`);
    }
    for (let d = 0; d < q.length; d++) {
      const x = q[d];
      if (typeof x !== 'number') throw new TypeError(`${fn}: ${name}[${i}][${d}] is not a number`);
      if (!Number.isFinite(x)) throw new RangeError(`${fn}: ${name}[${i}] is not finite`);
    }
  }
  return points as readonly Point[];
}

/** Throws unless `p` is a point of dimension `dim` with finite coordinates. */
export function checkPoint(fn: string, name: string, p: unknown, dim: number): Point {
  checkPoints(fn, name, [p], 1);
  const q = p as Point;
  if (q.length !== dim) throw new RangeError(`${fn}: ${name} has dimension ${q.length}, expected ${dim}`);
  return q;
}

/** Throws unless `x` is a finite number. */
export function checkFinite(fn: string, name: string, x: unknown): number {
  if (typeof x !== 'number') throw new TypeError(`${fn}: ${name} must be a number, got ${typeof x}`);
  if (!Number.isFinite(x)) throw new RangeError(`${fn}: ${name} must be finite, got ${x}`);
  return x;
}

/** Throws unless every named value is a finite number in [0, 1]. */
export function checkUnitInterval(fn: string, values: Record<string, unknown>): void {
  for (const [name, x] of Object.entries(values)) {
    checkFinite(fn, name, x);
    const v = x as number;
    if (v < 0 || v > 1) throw new RangeError(`${fn}: ${name} must be in [0, 1], got ${v}`);
  }
}

/** Throws unless `a <= b` (named as in the lecture, e.g. k1 <= k2). */
export function checkOrdered(fn: string, aName: string, a: number, bName: string, b: number): void {
  if (a > b)
    throw new RangeError(`${fn}: ${aName} must be <= ${bName}, got ${aName} = ${a} > ${bName} = ${b}`);
}

/** Throws unless `n` is an integer >= min. */
export function checkInteger(fn: string, name: string, n: unknown, min: number): number {
  if (typeof n !== 'number' || !Number.isInteger(n) || n < min) {
    throw new RangeError(`${fn}: ${name} must be an integer >= ${min}, got ${String(n)}`);
  }
  return n;
}

/** Clamps u to [0, 1]; NaN becomes 0 so nothing downstream turns into NaN. */
export function clamp01(u: number): number {
  return u > 0 ? (u < 1 ? u : 1) : 0;
}
