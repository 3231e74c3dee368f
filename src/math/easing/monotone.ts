import { checkPoints } from '../checks';
import type { AccelerationJump } from './ease-jumps';
import type { SpeedProfile } from './easing';
import type { Point } from '../types';

/** The designer's curve: a speed profile that knows its knots and the kinks of v there. */
export interface MonotoneSpeedCurve extends SpeedProfile {
  /** The interior knots' t (the points placed, without the ends). */
  readonly knots: readonly number[];
  /**
   * The jumps of a(t) at the knots: the cubic pieces meet with equal value and slope (C¹) but not
   * equal curvature, so v has a corner at every knot. Closed form from the two pieces either side.
   */
  readonly kinks: readonly AccelerationJump[];
}

/** Options of monotoneSpeedCurve: pin the velocity at the ends (0 for a true ease-in / ease-out). */
export interface MonotoneOptions {
  /** v(0); left free (the Fritsch–Carlson end slope) when undefined. Must be ≥ 0. */
  readonly startVelocity?: number;
  /** v(1); left free when undefined. Must be ≥ 0. */
  readonly endVelocity?: number;
}

/**
 * The speed-curve designer: a Fritsch–Carlson monotone cubic through (t, s) points, so distance never
 * runs backwards. (0, 0) and (1, 1) are added when missing; t must increase strictly, s must not decrease,
 * both within [0, 1]. peakVelocity / peakAcceleration are sampled at 1001 times (not closed form).
 */
export function monotoneSpeedCurve(
  points: readonly Point[],
  options: MonotoneOptions = {},
): MonotoneSpeedCurve {
  const fn = 'monotoneSpeedCurve';
  for (const key of ['startVelocity', 'endVelocity'] as const) {
    const v = options[key];
    if (v !== undefined && !(Number.isFinite(v) && v >= 0))
      throw new RangeError(`${fn}: options.${key} must be a finite number >= 0, got ${v}`);
  }
  checkPoints(fn, 'points', points, 0 as number);
  points.forEach((p, i) => {
    if (p.length !== 2)
      throw new RangeError(`${fn}: points[${i}] must be a (t, s) pair, got dimension ${p.length}`);
    if (p[0]! < 0 || p[0]! > 1 || p[1]! < 0 || p[1]! > 1)
      throw new RangeError(`${fn}: points[${i}] must lie in [0, 1]²`);
  });
  const pts = points.map((p) => [p[0]!, p[1]!] as [number, number]);
  if (pts.length === 0 || pts[0]![0] > 0) pts.unshift([0, 0]);
  if (pts[pts.length - 1]![0] < 1) pts.push([1, 1]);
  if (pts[0]![1] !== 0) throw new RangeError(`${fn}: the point at t = 0 must have s = 0`);
  if (pts[pts.length - 1]![1] !== 1) throw new RangeError(`${fn}: the point at t = 1 must have s = 1`);
  for (let i = 1; i < pts.length; i++) {
    if (!(pts[i]![0] > pts[i - 1]![0]))
      throw new RangeError(`${fn}: t must increase strictly (at points index ${i})`);
    if (pts[i]![1] < pts[i - 1]![1])
      throw new RangeError(`${fn}: s must not decrease (at points index ${i})`);
  }
  const n = pts.length - 1;
  const t = pts.map((p) => p[0]);
  const s = pts.map((p) => p[1]);
  const h = t.slice(1).map((x, i) => x - t[i]!);
  const delta = h.map((hi, i) => (s[i + 1]! - s[i]!) / hi);
  const m = t.map((_, i) =>
    i === 0 ? delta[0]! : i === n ? delta[n - 1]! : (delta[i - 1]! + delta[i]!) / 2,
  );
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
  // A pinned end slope: 0 keeps the piece monotone (Fritsch–Carlson's region contains a = 0); a positive
  // one is limited like any other slope so the first and last pieces stay monotone too.
  // (a, b) = (m_i, m_i+1)/Δ must stay in the circle a² + b² ≤ 9, the other end slope held.
  const pin = (i: number, other: number, v: number | undefined, d: number): void => {
    if (v === undefined) return;
    if (d === 0) {
      m[i] = 0;
      return;
    }
    const b = m[other]! / d;
    m[i] = Math.min(v, d * Math.sqrt(Math.max(0, 9 - b * b)));
  };
  pin(0, 1, options.startVelocity, delta[0]!);
  pin(n, n - 1, options.endVelocity, delta[n - 1]!);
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
      const v =
        (2 * u3 - 3 * u2 + 1) * s[i]! +
        (u3 - 2 * u2 + u) * h[i]! * m[i]! +
        (-2 * u3 + 3 * u2) * s[i + 1]! +
        (u3 - u2) * h[i]! * m[i + 1]!;
      return clamp(v);
    },
    velocity(x: number) {
      const [i, u] = locate(clamp(x));
      const d = ((6 * u * u - 6 * u) * (s[i]! - s[i + 1]!)) / h[i]!;
      return d + (3 * u * u - 4 * u + 1) * m[i]! + (3 * u * u - 2 * u) * m[i + 1]!;
    },
    acceleration(x: number) {
      const [i, u] = locate(clamp(x));
      const hi = h[i]!;
      return (
        ((12 * u - 6) * (s[i]! - s[i + 1]!)) / (hi * hi) +
        ((6 * u - 4) * m[i]! + (6 * u - 2) * m[i + 1]!) / hi
      );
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
  // a at the two ends of piece i: (12u − 6)(s_i − s_i+1)/h² + ((6u − 4) m_i + (6u − 2) m_i+1)/h at u = 0, 1.
  const aStart = (i: number): number =>
    (-6 * (s[i]! - s[i + 1]!)) / (h[i]! * h[i]!) + (-4 * m[i]! - 2 * m[i + 1]!) / h[i]!;
  const aEnd = (i: number): number =>
    (6 * (s[i]! - s[i + 1]!)) / (h[i]! * h[i]!) + (2 * m[i]! + 4 * m[i + 1]!) / h[i]!;
  const kinks: AccelerationJump[] = [];
  for (let i = 1; i < n; i++) {
    const before = aEnd(i - 1);
    const after = aStart(i);
    pa = Math.max(pa, Math.abs(before), Math.abs(after));
    if (Math.abs(after - before) > 1e-9 * (1 + Math.abs(before)))
      kinks.push({ t: t[i]!, before, after, impulse: 0 });
  }
  pa = Math.max(pa, Math.abs(aStart(0)), Math.abs(aEnd(n - 1)));
  return { ...profile, peakVelocity: pv, peakAcceleration: pa, knots: t.slice(1, n), kinks };
}
