import { checkInteger, checkPoints } from '../checks';
import { sampleAtU } from './moved';
import type { Curve, Point } from '../types';

let buffer: Float64Array = new Float64Array(0);

/**
 * Interpolation versus approximation, measured: the largest distance from any data point to the curve
 * sampled at samples + 1 equally spaced u (0 when the curve passes through them all at sample points).
 * Runs on every move of a drag: one reused sample buffer, squared distances in the inner loop.
 */
export function missDistance(curve: Curve, points: readonly Point[], samples = 600): number {
  const fn = 'missDistance';
  checkInteger(fn, 'samples', samples, 1);
  checkPoints(fn, 'points', points, 0);
  const dim = curve.dimension;
  points.forEach((p, i) => {
    if (p.length !== dim)
      throw new RangeError(`${fn}: points[${i}] has dimension ${p.length}, the curve ${dim}`);
  });
  buffer = sampleAtU(curve, samples + 1, buffer);
  let worst = 0;
  for (const p of points) {
    let near = Infinity;
    for (let i = 0; i <= samples; i++) {
      let q = 0;
      for (let d = 0; d < dim; d++) q += (buffer[i * dim + d]! - p[d]!) ** 2;
      if (q < near) near = q;
    }
    if (near > worst) worst = near;
  }
  return Math.sqrt(worst);
}
