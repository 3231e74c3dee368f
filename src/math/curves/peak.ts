import { checkInteger } from '../checks';
import type { Curve } from '../types';

/** Where one coordinate of a curve is largest: the parameter and the value. */
export interface Peak {
  readonly u: number;
  readonly value: number;
}

/**
 * The highest point of a curve in coordinate `d` (d = 1: the top of a 2-D curve): a scan at
 * samples + 1 equally spaced u, then a golden-section search in the scan's bracket around the best
 * sample, so the u found is good to ~1e-9 where the maximum is smooth (and ends count).
 */
export function highestPoint(curve: Curve, d = 1, samples = 400): Peak {
  const fn = 'highestPoint';
  checkInteger(fn, 'samples', samples, 2);
  checkInteger(fn, 'd', d, 0);
  if (d >= curve.dimension) throw new RangeError(`${fn}: coordinate ${d} of a ${curve.dimension}-D curve`);
  const f = (u: number): number => curve.at(u)[d]!;
  let best = 0;
  let top = f(0);
  for (let i = 1; i <= samples; i++) {
    const v = f(i / samples);
    if (v > top) [best, top] = [i, v];
  }
  let a = Math.max(0, (best - 1) / samples);
  let b = Math.min(1, (best + 1) / samples);
  const g = (Math.sqrt(5) - 1) / 2;
  for (let k = 0; k < 80 && b - a > 1e-12; k++) {
    const c = b - g * (b - a);
    const e = a + g * (b - a);
    if (f(c) > f(e)) b = e;
    else a = c;
  }
  const u = (a + b) / 2;
  const v = f(u);
  return v >= top ? { u, value: v } : { u: best / samples, value: top };
}
