import { checkPoints } from './checks';
import type { SpeedProfile } from './easing';
import type { Point } from './types';

/**
 * The speed-curve designer: a Fritsch–Carlson monotone cubic through (t, s) points, so distance never
 * runs backwards. (0, 0) and (1, 1) are added when missing; t must increase strictly, s must not decrease,
 * both within [0, 1]. peakVelocity / peakAcceleration are sampled at 1001 times (not closed form).
 */
export function monotoneSpeedCurve(points: readonly Point[]): SpeedProfile {
  const fn = 'monotoneSpeedCurve';
  checkPoints(fn, 'points', points, 0 as number);
  points.forEach((p, i) => {
    if (p.length !== 2) throw new RangeError(`${fn}: points[${i}] must be a (t, s) pair, got dimension ${p.length}`);
    if (p[0]! < 0 || p[0]! > 1 || p[1]! < 0 || p[1]! > 1) throw new RangeError(`${fn}: points[${i}] must lie in [0, 1]²`);
  });
  const pts = points.map((p) => [p[0]!, p[1]!] as [number, number]);
  if (pts.length === 0 || pts[0]![0] > 0) pts.unshift([0, 0]);
  if (pts[pts.length - 1]![0] < 1) pts.push([1, 1]);
  if (pts[0]![1] !== 0) throw new RangeError(`${fn}: the point at t = 0 must have s = 0`);
  if (pts[pts.length - 1]![1] !== 1) throw new RangeError(`${fn}: the point at t = 1 must have s = 1`);
  for (let i = 1; i < pts.length; i++) {
    if (!(pts[i]![0] > pts[i - 1]![0])) throw new RangeError(`${fn}: t must increase strictly (at points index ${i})`);
    if (pts[i]![1] < pts[i - 1]![1]) throw new RangeError(`${fn}: s must not decrease (at points index ${i})`);
  }
  const n = pts.length - 1;
  const t = pts.map((p) => p[0]);
  const s = pts.map((p) => p[1]);
  const h = t.slice(1).map((x, i) => x - t[i]!);
  const delta = h.map((hi, i) => (s[i + 1]! - s[i]!) / hi);
  const m = t.map((_, i) => (i === 0 ? delta[0]! : i === n ? delta[n - 1]! : (delta[i - 1]! + delta[i]!) / 2));
  for (let i = 0; i < n; i++) {
    const d = delta[i]!;
    if (d === 0) {
      m[i] = 0;
      m[i + 1] = 0;
      continue;
    }
    const a = m[i]! / d;
    const b = m[i + 1]! / d;
    if (a < 0) m[i] = 0;
    if (b < 0) m[i + 1] = 0;
    const r = a * a + b * b;
    if (r > 9) {
      const tau = 3 / Math.sqrt(r);
      m[i] = tau * a * d;
      m[i + 1] = tau * b * d;
    }
  }
  function locate(x: number): [number, number] {
    let i = 0;
    while (i < n - 1 && x > t[i + 1]!) i++;
    return [i, (x - t[i]!) / h[i]!];
  }
  const clamp = (x: number): number => (x > 0 ? (x < 1 ? x : 1) : 0);
  const profile = {
    distance(x: number) {
      const xc = clamp(x);
      if (xc === 0 || xc === 1) return xc;
      const [i, u] = locate(xc);
      const u2 = u * u;
      const u3 = u2 * u;
      const v = (2 * u3 - 3 * u2 + 1) * s[i]! + (u3 - 2 * u2 + u) * h[i]! * m[i]! + (-2 * u3 + 3 * u2) * s[i + 1]! + (u3 - u2) * h[i]! * m[i + 1]!;
      return clamp(v);
    },
    velocity(x: number) {
      const [i, u] = locate(clamp(x));
      const d = (6 * u * u - 6 * u) * (s[i]! - s[i + 1]!) / h[i]!;
      return d + (3 * u * u - 4 * u + 1) * m[i]! + (3 * u * u - 2 * u) * m[i + 1]!;
    },
    acceleration(x: number) {
      const [i, u] = locate(clamp(x));
      const hi = h[i]!;
      return ((12 * u - 6) * (s[i]! - s[i + 1]!)) / (hi * hi) + ((6 * u - 4) * m[i]! + (6 * u - 2) * m[i + 1]!) / hi;
    },
    peakVelocity: 0,
    peakAcceleration: 0,
  };
  let pv = 0;
  let pa = 0;
  for (let k = 0; k <= 1000; k++) {
    pv = Math.max(pv, profile.velocity(k / 1000));
    pa = Math.max(pa, Math.abs(profile.acceleration(k / 1000)));
  }
  return { ...profile, peakVelocity: pv, peakAcceleration: pa };
}
