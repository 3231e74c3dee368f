import { checkPoint, checkPoints } from '../checks';
import { solveLinear } from '../lin-solve';
import type { Point } from '../types';

/**
 * Spatial keyframing (Igarashi, Moscovich and Hughes, SCA 2005): each marker position carries a key
 * pose; the pose at any position is a radial-basis-function interpolation with φ(r) = r plus a linear
 * polynomial, exact at every marker. The polynomial uses only the directions the markers span (so 2
 * markers in 3-D still give a regular system of size n + k + 1, k = affine dimension of the markers).
 */
export function spatialKeyframes(
  markers: readonly Point[],
  poses: readonly Point[],
): (position: Point) => number[] {
  const fn = 'spatialKeyframes';
  checkPoints(fn, 'markers', markers, 1);
  checkPoints(fn, 'poses', poses, 1);
  if (poses.length !== markers.length) {
    throw new RangeError(
      `${fn}: needs one pose per marker, got ${poses.length} poses for ${markers.length} markers`,
    );
  }
  const n = markers.length;
  const dim = markers[0]!.length;
  const poseDim = poses[0]!.length;
  const ms = markers.map((p) => p.slice());
  const ps = poses.map((p) => p.slice());
  const dist = (a: Point, b: Point): number => Math.hypot(...a.map((x, d) => x - b[d]!));
  for (let i = 0; i < n; i++) {
    for (let j = i + 1; j < n; j++) {
      if (dist(ms[i]!, ms[j]!) === 0) throw new RangeError(`${fn}: markers[${i}] and markers[${j}] coincide`);
    }
  }
  // orthonormal basis of the markers' affine span (Gram–Schmidt on m_i − m_0)
  const origin = ms[0]!;
  const axes: number[][] = [];
  let scale = 0;
  for (const m of ms) scale = Math.max(scale, dist(m, origin));
  for (const m of ms.slice(1)) {
    const v = m.map((x, d) => x - origin[d]!);
    for (const e of axes) {
      const c = v.reduce((s, x, d) => s + x * e[d]!, 0);
      for (let d = 0; d < dim; d++) v[d] = v[d]! - c * e[d]!;
    }
    const len = Math.hypot(...v);
    if (len > 1e-10 * scale && axes.length < dim) axes.push(v.map((x) => x / len));
  }
  const k = axes.length;
  const poly = (x: Point): number[] => [
    1,
    ...axes.map((e) => e.reduce((s, ed, d) => s + ed * (x[d]! - origin[d]!), 0)),
  ];
  const size = n + k + 1;
  const A: number[][] = Array.from({ length: size }, () => new Array<number>(size).fill(0));
  const B: number[][] = Array.from({ length: size }, (_, r) =>
    r < n ? ps[r]!.slice() : new Array<number>(poseDim).fill(0),
  );
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < n; j++) A[i]![j] = dist(ms[i]!, ms[j]!);
    poly(ms[i]!).forEach((v, c) => {
      A[i]![n + c] = v;
      A[n + c]![i] = v;
    });
  }
  const X = solveLinear(A, B, fn);
  return (position: Point) => {
    checkPoint(fn, 'position', position, dim);
    for (let i = 0; i < n; i++) if (ms[i]!.every((x, d) => x === position[d])) return ps[i]!.slice();
    const out = new Array<number>(poseDim).fill(0);
    for (let i = 0; i < n; i++) {
      const r = dist(ms[i]!, position);
      for (let d = 0; d < poseDim; d++) out[d] = out[d]! + r * X[i]![d]!;
    }
    poly(position).forEach((v, c) => {
      for (let d = 0; d < poseDim; d++) out[d] = out[d]! + v * X[n + c]![d]!;
    });
    return out;
  };
}
