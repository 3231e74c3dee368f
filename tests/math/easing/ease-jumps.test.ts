import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  accelerationAtRest,
  accelerationJumps,
  constantSpeed,
  easeMeasures,
  jumpSize,
  largestGap,
  monotoneSpeedCurve,
  parabolicEase,
  sineEase,
  sineLinearEase,
  stepSamples,
  type SpeedProfile,
} from '../../../src/math';
import { CONTINUITY, IDENTITY } from '../tolerances';

/** One-sided limits read off the profile itself, 1e-9 either side (an independent look at each jump). */
function sides(p: SpeedProfile, t: number): [number, number] {
  const a = accelerationAtRest(p);
  return [a(t - 1e-9), a(t + 1e-9)];
}

describe('acceleration jumps', () => {
  it('sine ease: two jumps of π²/2, at t = 0 (0 → π²/2) and t = 1 (−π²/2 → 0)', () => {
    const j = accelerationJumps(sineEase);
    expect(j.map((x) => x.t)).toEqual([0, 1]);
    expect(Math.abs(j[0]!.after - (Math.PI * Math.PI) / 2)).toBeLessThan(IDENTITY);
    expect(j[0]!.before).toBe(0);
    expect(Math.abs(j[1]!.before + (Math.PI * Math.PI) / 2)).toBeLessThan(IDENTITY);
    for (const x of j) expect(Math.abs(jumpSize(x) - (Math.PI * Math.PI) / 2)).toBeLessThan(IDENTITY);
    expect(sineEase.peakVelocity).toBe(Math.PI / 2);
  });
  it('sine+linear: jumps at 0 and 1 only; a is continuous at k1 and k2', () => {
    const e = sineLinearEase(0.25, 0.7);
    const j = accelerationJumps(e);
    expect(j.map((x) => x.t)).toEqual([0, 1]);
    expect(Math.abs(e.f - 0.80014)).toBeLessThan(1e-6);
    expect(Math.abs(j[0]!.after - Math.PI / (2 * 0.25 * e.f))).toBeLessThan(IDENTITY);
    expect(Math.abs(j[1]!.before + Math.PI / (2 * 0.3 * e.f))).toBeLessThan(IDENTITY);
    for (const k of [0.25, 0.7]) {
      const [l, r] = sides(e, k);
      expect(Math.abs(l - r)).toBeLessThan(CONTINUITY * 100);
    }
  });
  it('sine+linear with k1 = 0: the velocity jumps at t = 0 (an impulse of 1/f)', () => {
    const e = sineLinearEase(0, 0.7);
    const j0 = accelerationJumps(e)[0]!;
    expect(j0.t).toBe(0);
    expect(Math.abs(j0.impulse - 1 / e.f)).toBeLessThan(IDENTITY);
    expect(jumpSize(j0)).toBe(Infinity);
  });
  it('parabolic at the slide defaults: v0 = 1.429, A = D = 4.76, four jumps A, A, D, D', () => {
    const e = parabolicEase(0.3, 0.7);
    expect(Math.abs(e.v0 - 2 / 1.4)).toBeLessThan(IDENTITY);
    expect(e.v0.toFixed(3)).toBe('1.429');
    expect(e.A.toFixed(2)).toBe('4.76');
    const j = accelerationJumps(e);
    expect(j.map((x) => x.t)).toEqual([0, 0.3, 0.7, 1]);
    expect(j.map((x) => [x.before, x.after])).toEqual([
      [0, e.A],
      [e.A, 0],
      [0, -e.D],
      [-e.D, 0],
    ]);
  });
  it('parabolic with t1 = t2: three jumps, the middle one A + D', () => {
    const e = parabolicEase(0.4, 0.4);
    const j = accelerationJumps(e);
    expect(j.length).toBe(3);
    expect(Math.abs(jumpSize(j[1]!) - (e.A + e.D))).toBeLessThan(IDENTITY);
  });
  it('every listed jump agrees with the profile either side of it (seeded)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.05, max: 0.95, noNaN: true }),
        fc.double({ min: 0.05, max: 0.95, noNaN: true }),
        (a, b) => {
          const [t1, t2] = a <= b ? [a, b] : [b, a];
          if (t2 - t1 < 1e-3 && t2 !== t1) return;
          for (const p of [parabolicEase(t1, t2), sineLinearEase(t1, t2)]) {
            for (const j of accelerationJumps(p)) {
              const [l, r] = sides(p, j.t);
              expect(Math.abs(l - j.before)).toBeLessThan(1e-6 * (1 + Math.abs(j.before)) * 1e2);
              expect(Math.abs(r - j.after)).toBeLessThan(1e-6 * (1 + Math.abs(j.after)) * 1e2);
            }
          }
        },
      ),
      { seed: 17, numRuns: 200 },
    );
  });
  it('constant speed: the velocity jumps at both ends', () => {
    const j = accelerationJumps(constantSpeed);
    expect(j.map((x) => x.impulse)).toEqual([1, -1]);
  });
  it('stepSamples draws a jump as two points at the same t with the two limits', () => {
    const e = parabolicEase(0.3, 0.7);
    const { xs, ys } = stepSamples(accelerationAtRest(e), accelerationJumps(e), -0.2, 1.2, 100);
    for (const j of accelerationJumps(e)) {
      const i = xs.indexOf(j.t);
      expect(i).toBeGreaterThan(0);
      expect(xs[i + 1]).toBe(j.t);
      expect([ys[i], ys[i + 1]]).toEqual([j.before, j.after]);
    }
    for (let i = 1; i < xs.length; i++) expect(xs[i]!).toBeGreaterThanOrEqual(xs[i - 1]!);
    expect(() => stepSamples(Math.sin, [], 1, 1)).toThrow(RangeError);
  });
});

describe('comparing two eases', () => {
  it('sine vs parabolic(0.3, 0.7): peaks, jump counts and sizes', () => {
    const s = easeMeasures(sineEase);
    const p = easeMeasures(parabolicEase(0.3, 0.7));
    expect(s.jumps.length).toBe(2);
    expect(p.jumps.length).toBe(4);
    expect(Math.abs(s.largestJump - (Math.PI * Math.PI) / 2)).toBeLessThan(IDENTITY);
    expect(Math.abs(p.largestJump - 2 / 1.4 / 0.3)).toBeLessThan(IDENTITY);
    expect(p.peakVelocity).toBeLessThan(s.peakVelocity);
  });
  it('largestGap finds the largest |s_sine − s_parabolic| of a dense scan, at least as large', () => {
    const e = parabolicEase(0.3, 0.7);
    const { t, gap } = largestGap(sineEase, e);
    let scan = 0;
    for (let i = 0; i <= 100000; i++)
      scan = Math.max(scan, Math.abs(sineEase.distance(i / 1e5) - e.distance(i / 1e5)));
    expect(Math.abs(gap)).toBeGreaterThanOrEqual(scan - 1e-12);
    expect(Math.abs(gap) - scan).toBeLessThan(1e-9);
    expect(Math.abs(gap - (sineEase.distance(t) - e.distance(t)))).toBe(0);
    expect(Math.abs(gap)).toBeLessThan(0.05);
  });
});

describe('the designer: a monotone cubic with pinned ends and its kinks', () => {
  const pts = [
    [0.3, 0.08],
    [0.55, 0.55],
    [0.8, 0.85],
  ];
  it('pinned end velocities are exact; free ones are not 0 here', () => {
    const free = monotoneSpeedCurve(pts);
    expect(free.velocity(0)).toBeGreaterThan(0.1);
    const ease = monotoneSpeedCurve(pts, { startVelocity: 0, endVelocity: 0 });
    expect(ease.velocity(0)).toBe(0);
    expect(Math.abs(ease.velocity(1))).toBeLessThan(IDENTITY);
    expect(ease.distance(0)).toBe(0);
    expect(ease.distance(1)).toBe(1);
    expect(() => monotoneSpeedCurve(pts, { startVelocity: -1 })).toThrow(RangeError);
  });
  it('kinks: one jump of a per knot, matching the pieces either side', () => {
    const e = monotoneSpeedCurve(pts, { startVelocity: 0, endVelocity: 0 });
    expect(e.knots).toEqual([0.3, 0.55, 0.8]);
    expect(e.kinks.map((k) => k.t)).toEqual([0.3, 0.55, 0.8]);
    for (const k of e.kinks) {
      expect(Math.abs(e.acceleration(k.t - 1e-9) - k.before)).toBeLessThan(1e-5 * (1 + Math.abs(k.before)));
      expect(Math.abs(e.acceleration(k.t + 1e-9) - k.after)).toBeLessThan(1e-5 * (1 + Math.abs(k.after)));
      // v itself is continuous at a knot (C¹): only its slope jumps.
      expect(Math.abs(e.velocity(k.t - 1e-9) - e.velocity(k.t + 1e-9))).toBeLessThan(CONTINUITY * 100);
    }
    expect(e.peakAcceleration).toBeGreaterThanOrEqual(
      Math.max(...e.kinks.map((k) => Math.max(Math.abs(k.before), Math.abs(k.after)))),
    );
    // accelerationJumps lists the kinks between the ends.
    expect(accelerationJumps(e).map((j) => j.t)).toEqual([0, 0.3, 0.55, 0.8, 1]);
  });
  it('monotone for any pinned end velocity (seeded)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 5, noNaN: true }),
        fc.double({ min: 0, max: 5, noNaN: true }),
        (v0, v1) => {
          const e = monotoneSpeedCurve(pts, { startVelocity: v0, endVelocity: v1 });
          let prev = 0;
          for (let i = 0; i <= 400; i++) {
            const d = e.distance(i / 400);
            expect(d).toBeGreaterThanOrEqual(prev - 1e-12);
            prev = d;
          }
        },
      ),
      { seed: 4187, numRuns: 40 },
    );
  });
});
