import { checkPoints, clamp01 } from '../checks';
import type { NumericArray, Point } from '../types';

/**
 * de Casteljau's construction: n + 1 controls, n rounds of linear interpolation at u, the last round
 * one point, P(u) of the degree-n Bézier curve. Each lerp is exact at u = 0 and u = 1, so the levels
 * there are copies of the controls and P(0) = first control, P(1) = last, bit for bit.
 */

/** Points of the whole triangle for n + 1 controls: (n + 1)(n + 2)/2. */
export function deCasteljauSize(controls: number): number {
  return ((controls + 1) * controls) / 2;
}

/**
 * The triangle flattened into `out`, level by level (level 0: the controls, level k: n + 1 − k points,
 * `dimension` numbers each), without allocating; u clamped to [0, 1]. Returns `out`.
 */
export function deCasteljauInto<T extends NumericArray>(controls: readonly Point[], u: number, out: T): T {
  const fn = 'deCasteljauInto';
  checkPoints(fn, 'controls', controls, 1);
  const m = controls.length;
  const dim = controls[0]!.length;
  const need = deCasteljauSize(m) * dim;
  if (out.length < need) throw new RangeError(`${fn}: out needs at least ${need} numbers, got ${out.length}`);
  const t = clamp01(u);
  for (let i = 0; i < m; i++) for (let d = 0; d < dim; d++) out[i * dim + d] = controls[i]![d]!;
  let prev = 0; // first number of the previous level
  for (let size = m - 1; size >= 1; size--) {
    const next = prev + (size + 1) * dim;
    for (let i = 0; i < size; i++) {
      for (let d = 0; d < dim; d++) {
        const a = out[prev + i * dim + d]!;
        const b = out[prev + (i + 1) * dim + d]!;
        // the ends by copy, not by arithmetic: (1 − 0)·a + 0·b would turn −0 into +0
        out[next + i * dim + d] = t === 0 ? a : t === 1 ? b : (1 - t) * a + t * b;
      }
    }
    prev = next;
  }
  return out;
}

/** The levels as fresh arrays: levels[0] the controls, levels[k] n + 1 − k points, levels[n] = [P(u)]. */
export function deCasteljau(controls: readonly Point[], u: number): number[][][] {
  checkPoints('deCasteljau', 'controls', controls, 1);
  const m = controls.length;
  const dim = controls[0]!.length;
  const flat = deCasteljauInto(controls, u, new Float64Array(deCasteljauSize(m) * dim));
  const levels: number[][][] = [];
  let at = 0;
  for (let size = m; size >= 1; size--) {
    const level: number[][] = [];
    for (let i = 0; i < size; i++, at += dim) level.push(Array.from(flat.subarray(at, at + dim)));
    levels.push(level);
  }
  return levels;
}
