import { checkInteger, checkPoints } from '../checks';
import { sampleAtU } from './moved';
import type { Curve, Point } from '../types';

/** Distance from a point to the segment a–b (a point when a = b), in any dimension. */
export function distanceToSegment(p: Point, a: Point, b: Point): number {
  let ab2 = 0;
  let t = 0;
  for (let d = 0; d < p.length; d++) {
    const e = b[d]! - a[d]!;
    ab2 += e * e;
    t += (p[d]! - a[d]!) * e;
  }
  t = ab2 > 0 ? Math.min(1, Math.max(0, t / ab2)) : 0;
  let q = 0;
  for (let d = 0; d < p.length; d++) q += (p[d]! - (a[d]! + t * (b[d]! - a[d]!))) ** 2;
  return Math.sqrt(q);
}

/**
 * How far a curve strays from a polygon (the control polygon of an interpolating spline): the
 * largest distance from the curve, sampled at samples + 1 equally spaced u, to the nearest point of
 * the polyline through `vertices`. The curve stays inside the band of that half-width around it.
 */
export function distanceFromPolyline(curve: Curve, vertices: readonly Point[], samples = 800): number {
  const fn = 'distanceFromPolyline';
  checkInteger(fn, 'samples', samples, 1);
  checkPoints(fn, 'vertices', vertices, 1);
  const dim = curve.dimension;
  vertices.forEach((v, i) => {
    if (v.length !== dim)
      throw new RangeError(`${fn}: vertices[${i}] has dimension ${v.length}, the curve ${dim}`);
  });
  const xs = sampleAtU(curve, samples + 1);
  const p = new Array<number>(dim);
  let worst = 0;
  for (let i = 0; i <= samples; i++) {
    for (let d = 0; d < dim; d++) p[d] = xs[i * dim + d]!;
    let near = vertices.length === 1 ? distanceToSegment(p, vertices[0]!, vertices[0]!) : Infinity;
    for (let k = 0; k + 1 < vertices.length; k++)
      near = Math.min(near, distanceToSegment(p, vertices[k]!, vertices[k + 1]!));
    if (near > worst) worst = near;
  }
  return worst;
}
