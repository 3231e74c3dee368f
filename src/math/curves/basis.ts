import { matrix4, multiply4, rowTimesMatrix4 } from '../matrix';
import type { Matrix4, Point } from '../types';

/** The lecture's cubic bases in the convention P(u) = Uᵀ M G, Uᵀ = [u³, u², u, 1], row-major as printed. */

/** Hermite basis: G = [P(0), P(1), P'(0), P'(1)]. */
export const HERMITE: Matrix4 = matrix4([
  [2, -2, 1, 1],
  [-3, 3, -2, -1],
  [0, 0, 1, 0],
  [1, 0, 0, 0],
]);

/** Maps Bézier controls [p1, p2, p3, p4] to Hermite geometry [p1, p4, 3(p2 − p1), 3(p4 − p3)]. */
export const BEZIER_TO_HERMITE: Matrix4 = matrix4([
  [1, 0, 0, 0],
  [0, 0, 0, 1],
  [-3, 3, 0, 0],
  [0, 0, -3, 3],
]);

/** Bézier basis, derived (not retyped) as HERMITE × BEZIER_TO_HERMITE. */
export const BEZIER: Matrix4 = multiply4(HERMITE, BEZIER_TO_HERMITE);

/** Maps [p1, p2, p3, p4] to Hermite geometry [p2, p3, s(p3 − p1), s(p4 − p2)] (s = tension). */
export function catmullRomToHermite(tension = 0.5): Matrix4 {
  const s = tension;
  return matrix4([
    [0, 1, 0, 0],
    [0, 0, 1, 0],
    [-s, 0, s, 0],
    [0, -s, 0, s],
  ]);
}

/** Catmull-Rom basis in tension s, derived as HERMITE × catmullRomToHermite(s). */
export function catmullRom(tension = 0.5): Matrix4 {
  if (!Number.isFinite(tension)) throw new RangeError(`catmullRom: tension must be finite, got ${tension}`);
  return multiply4(HERMITE, catmullRomToHermite(tension));
}

/** The power basis Uᵀ(u) = [u³, u², u, 1]. */
export function powerBasis(u: number): [number, number, number, number] {
  return [u * u * u, u * u, u, 1];
}

/** The order-th derivative of the power basis: [3u², 2u, 1, 0], [6u, 2, 0, 0], [6, 0, 0, 0], then 0. */
export function powerBasisDerivative(u: number, order: number): [number, number, number, number] {
  switch (order) {
    case 0:
      return powerBasis(u);
    case 1:
      return [3 * u * u, 2 * u, 1, 0];
    case 2:
      return [6 * u, 2, 0, 0];
    case 3:
      return [6, 0, 0, 0];
    default:
      return [0, 0, 0, 0];
  }
}

/** The four blending weights Uᵀ M at u (they sum to 1 for an interpolating or Bézier basis). */
export function blend(m: Matrix4, u: number): [number, number, number, number] {
  return rowTimesMatrix4(powerBasis(u), m);
}

function combine(w: readonly number[], g: readonly Point[], fn: string): number[] {
  if (g.length !== 4) throw new RangeError(`${fn}: G must have 4 points, got ${g.length}`);
  const dim = g[0]!.length;
  const out = new Array<number>(dim).fill(0);
  for (let k = 0; k < 4; k++) {
    const p = g[k]!;
    if (p.length !== dim) throw new RangeError(`${fn}: G[${k}] has dimension ${p.length}, expected ${dim}`);
    for (let d = 0; d < dim; d++) out[d]! += w[k]! * p[d]!;
  }
  return out;
}

/** One cubic segment P(u) = Uᵀ M G for four geometry rows G (points or tangents). */
export function evalCubic(m: Matrix4, g: readonly Point[], u: number): number[] {
  return combine(blend(m, u), g, 'evalCubic');
}

/** d^order/du^order of Uᵀ M G (order 1 or 2; 0 is the position, 3 the constant third derivative). */
export function evalCubicDerivative(m: Matrix4, g: readonly Point[], u: number, order = 1): number[] {
  if (!Number.isInteger(order) || order < 0) {
    throw new RangeError(`evalCubicDerivative: order must be an integer >= 0, got ${order}`);
  }
  return combine(rowTimesMatrix4(powerBasisDerivative(u, order), m), g, 'evalCubicDerivative');
}

/** Linear interpolation (1 − u) p1 + u p2, exact at u = 0 and u = 1. */
export function lerp(p1: Point, p2: Point, u: number): number[] {
  if (p1.length !== p2.length) {
    throw new RangeError(`lerp: p1 and p2 must have the same dimension, got ${p1.length} and ${p2.length}`);
  }
  if (u === 0) return p1.slice();
  if (u === 1) return p2.slice();
  return p1.map((a, d) => (1 - u) * a + u * p2[d]!);
}
