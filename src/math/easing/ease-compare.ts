import { accelerationJumps, jumpSize, type AccelerationJump } from './ease-jumps';
import type { SpeedProfile } from './easing';

/**
 * Two eases side by side (sine vs parabolic): not "which peak is lower" alone, but every measure a
 * viewer feels: top speed, the largest acceleration, how often and how hard the acceleration jumps,
 * and how far apart the two objects ever get.
 */

export interface EaseMeasures {
  readonly peakVelocity: number;
  readonly peakAcceleration: number;
  readonly jumps: readonly AccelerationJump[];
  /** The largest jump of a(t) (Infinity if the velocity itself jumps). */
  readonly largestJump: number;
}

export function easeMeasures(p: SpeedProfile): EaseMeasures {
  const jumps = accelerationJumps(p);
  return {
    peakVelocity: p.peakVelocity,
    peakAcceleration: p.peakAcceleration,
    jumps,
    largestJump: jumps.reduce((m, j) => Math.max(m, jumpSize(j)), 0),
  };
}

/** s_a(t) − s_b(t), the lead of a over b in units of the whole distance. */
export function distanceGap(a: SpeedProfile, b: SpeedProfile): (t: number) => number {
  return (t) => a.distance(t) - b.distance(t);
}

/**
 * The largest |s_a − s_b| on [0, 1] and where: a scan of `samples` intervals, then a golden-section
 * refinement of |gap| on the best sample's two neighbouring intervals (the gap is smooth within a phase).
 */
export function largestGap(a: SpeedProfile, b: SpeedProfile, samples = 400): { t: number; gap: number } {
  const g = distanceGap(a, b);
  let best = 0;
  let bestAbs = -1;
  for (let i = 0; i <= samples; i++) {
    const v = Math.abs(g(i / samples));
    if (v > bestAbs) {
      bestAbs = v;
      best = i;
    }
  }
  let lo = Math.max(0, (best - 1) / samples);
  let hi = Math.min(1, (best + 1) / samples);
  const phi = (Math.sqrt(5) - 1) / 2;
  let x1 = hi - phi * (hi - lo);
  let x2 = lo + phi * (hi - lo);
  let f1 = Math.abs(g(x1));
  let f2 = Math.abs(g(x2));
  for (let k = 0; k < 80 && hi - lo > 1e-13; k++) {
    if (f1 < f2) {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + phi * (hi - lo);
      f2 = Math.abs(g(x2));
    } else {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - phi * (hi - lo);
      f1 = Math.abs(g(x1));
    }
  }
  const t = Math.abs(g(best / samples)) >= Math.max(f1, f2) ? best / samples : (lo + hi) / 2;
  return { t, gap: g(t) };
}
