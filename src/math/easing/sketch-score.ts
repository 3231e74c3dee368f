import { checkFinite } from '../checks';
import { gaussLegendre } from '../gauss';

/**
 * Scoring a sketch: a student's few points (t_i, v_i), joined by straight lines, against the true
 * curve f(t) over [t_0, t_n]. The RMS error integrates (sketch − f)² exactly to rounding for a smooth f
 * (8-point Gauss–Legendre per piece: the sketch is a line there, f smooth); the largest error is read
 * at 64 points per piece and at the points themselves.
 */
export interface SketchScore {
  /** sqrt( ∫ (sketch − f)² dt / (t_n − t_0) ). */
  readonly rms: number;
  /** The largest |sketch − f| seen and where. */
  readonly max: number;
  readonly at: number;
}

export function sketchScore(points: readonly (readonly number[])[], f: (t: number) => number): SketchScore {
  const fn = 'sketchScore';
  if (points.length < 2) throw new RangeError(`${fn}: needs at least 2 points, got ${points.length}`);
  points.forEach((p, i) => {
    checkFinite(fn, `points[${i}][0]`, p[0] ?? NaN);
    checkFinite(fn, `points[${i}][1]`, p[1] ?? NaN);
    if (i > 0 && !(p[0]! > points[i - 1]![0]!))
      throw new RangeError(`${fn}: points[${i}] must lie right of points[${i - 1}] (t increasing)`);
  });
  let sum = 0;
  let max = -1;
  let at = points[0]![0]!;
  for (let i = 1; i < points.length; i++) {
    const [a, va] = points[i - 1] as [number, number];
    const [b, vb] = points[i] as [number, number];
    const line = (t: number): number => va + ((vb - va) * (t - a)) / (b - a);
    sum += gaussLegendre((t) => (line(t) - f(t)) ** 2, a, b, 8);
    for (let k = 0; k <= 64; k++) {
      const t = a + ((b - a) * k) / 64;
      const e = Math.abs(line(t) - f(t));
      if (e > max) {
        max = e;
        at = t;
      }
    }
  }
  const span = points[points.length - 1]![0]! - points[0]![0]!;
  return { rms: Math.sqrt(sum / span), max, at };
}
