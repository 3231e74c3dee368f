import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  constantSpeed,
  gaussLegendre,
  monotoneSpeedCurve,
  parabolicEase,
  sineEase,
  sineLinearEase,
} from '../../../src/math';
import type { SpeedProfile } from '../../../src/math';
import { CONTINUITY, IDENTITY, SECOND_DIFFERENCE } from '../tolerances';

function integral(f: (t: number) => number, cuts: number[]): number {
  let sum = 0;
  for (let i = 0; i + 1 < cuts.length; i++) sum += gaussLegendre(f, cuts[i]!, cuts[i + 1]!, 20);
  return sum;
}

function exactEnds(p: SpeedProfile): void {
  expect(p.distance(0)).toBe(0);
  expect(p.distance(1)).toBe(1);
  expect(p.distance(-1)).toBe(0);
  expect(p.distance(2)).toBe(1);
}

describe('speed profiles', () => {
  it('exact ends for every profile', () => {
    [
      constantSpeed,
      sineEase,
      sineLinearEase(0.2, 0.7),
      parabolicEase(0.3, 0.8),
      monotoneSpeedCurve([[0.5, 0.2]]),
    ].forEach(exactEnds);
  });
  it('sine ease is ½ sin(tπ − π/2) + ½ with v = π/2 sin(πt)', () => {
    expect(Math.abs(sineEase.distance(0.5) - 0.5)).toBeLessThan(IDENTITY);
    expect(Math.abs(sineEase.velocity(0.5) - Math.PI / 2)).toBeLessThan(IDENTITY);
  });
  it('sine-linear ease: velocity continuous at k1 and k2, ∫v dt = 1, normalised by f', () => {
    const e = sineLinearEase(0.2, 0.7);
    expect(Math.abs(e.f - (0.4 / Math.PI + 0.5 + 0.6 / Math.PI))).toBeLessThan(IDENTITY);
    for (const k of [0.2, 0.7])
      expect(Math.abs(e.velocity(k - 1e-9) - e.velocity(k + 1e-9))).toBeLessThan(CONTINUITY);
    expect(Math.abs(integral((t) => e.velocity(t), [0, 0.2, 0.7, 1]) - 1)).toBeLessThan(IDENTITY);
    expect(Math.abs(e.distance(0.7) - integral((t) => e.velocity(t), [0, 0.2, 0.7]))).toBeLessThan(IDENTITY);
  });
  it('parabolic ease: constant acceleration per phase, A·t1 = D·(1 − t2) = v0, continuous velocity, ∫v = 1', () => {
    const e = parabolicEase(0.25, 0.6);
    expect(Math.abs(e.v0 - 2 / 1.35)).toBeLessThan(IDENTITY);
    expect(Math.abs(e.A * 0.25 - e.D * 0.4)).toBeLessThan(IDENTITY);
    for (const t of [0.01, 0.1, 0.24]) expect(e.acceleration(t)).toBe(e.A);
    for (const t of [0.3, 0.5]) expect(e.acceleration(t)).toBe(0);
    for (const t of [0.61, 0.9, 1]) expect(e.acceleration(t)).toBe(-e.D);
    for (const k of [0.25, 0.6])
      expect(Math.abs(e.velocity(k - 1e-9) - e.velocity(k + 1e-9))).toBeLessThan(CONTINUITY);
    expect(Math.abs(integral((t) => e.velocity(t), [0, 0.25, 0.6, 1]) - 1)).toBeLessThan(IDENTITY);
    // second differences of distance are constant inside a phase
    const h = 0.01;
    const dd = (t: number) => (e.distance(t + h) - 2 * e.distance(t) + e.distance(t - h)) / (h * h);
    expect(Math.abs(dd(0.1) - e.A)).toBeLessThan(SECOND_DIFFERENCE);
    expect(Math.abs(dd(0.8) + e.D)).toBeLessThan(SECOND_DIFFERENCE);
  });
  it('degenerate parameters give finite numbers, never NaN', () => {
    const cases = [
      sineLinearEase(0, 0),
      sineLinearEase(0, 1),
      sineLinearEase(1, 1),
      sineLinearEase(0.5, 0.5),
      parabolicEase(0, 1),
      parabolicEase(0, 0),
      parabolicEase(1, 1),
      parabolicEase(0.5, 0.5),
    ];
    for (const p of cases) {
      exactEnds(p);
      for (let k = 0; k <= 100; k++) {
        const t = k / 100;
        expect(Number.isFinite(p.distance(t))).toBe(true);
        expect(Number.isFinite(p.velocity(t))).toBe(true);
        expect(Number.isNaN(p.acceleration(t))).toBe(false);
      }
      expect(Number.isNaN(p.peakAcceleration)).toBe(false);
    }
    expect(parabolicEase(0, 1).velocity(0.5)).toBe(1);
    expect(parabolicEase(0, 0.5).A).toBe(Infinity);
  });
  it('property: distance is monotone and within [0, 1] for random parameters', () => {
    const pair = fc
      .tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.double({ min: 0, max: 1, noNaN: true }))
      .map(([a, b]): [number, number] => (a <= b ? [a, b] : [b, a]));
    fc.assert(
      fc.property(
        pair,
        pair,
        fc.array(
          fc.tuple(
            fc.double({ min: 0.001, max: 0.999, noNaN: true }),
            fc.double({ min: 0, max: 1, noNaN: true }),
          ),
          { maxLength: 5 },
        ),
        ([k1, k2], [t1, t2], raw) => {
          const ts = [...new Set(raw.map(([t]) => t))].sort((a, b) => a - b);
          const ss = raw
            .map(([, s]) => s)
            .sort((a, b) => a - b)
            .slice(0, ts.length);
          const designer = monotoneSpeedCurve(ts.map((t, i) => [t, ss[i]!]));
          for (const p of [sineLinearEase(k1, k2), parabolicEase(t1, t2), designer]) {
            let prev = 0;
            let bad = 0;
            for (let k = 0; k <= 200; k++) {
              const d = p.distance(k / 200);
              if (!(d >= prev - IDENTITY && d >= 0 && d <= 1)) bad++;
              prev = d;
            }
            expect(bad).toBe(0);
          }
        },
      ),
      { seed: 42, numRuns: 100 },
    );
  });
  it('monotone speed curve passes through its points', () => {
    const p = monotoneSpeedCurve([
      [0, 0],
      [0.3, 0.1],
      [0.6, 0.9],
      [1, 1],
    ]);
    expect(Math.abs(p.distance(0.3) - 0.1)).toBeLessThan(IDENTITY);
    expect(Math.abs(p.distance(0.6) - 0.9)).toBeLessThan(IDENTITY);
  });
  it('rejects bad input', () => {
    expect(() => sineLinearEase(0.8, 0.2)).toThrow(
      'sineLinearEase: k1 must be <= k2, got k1 = 0.8 > k2 = 0.2',
    );
    expect(() => sineLinearEase(-0.1, 0.2)).toThrow('sineLinearEase: k1 must be in [0, 1], got -0.1');
    expect(() => parabolicEase(0.5, 0.4)).toThrow('parabolicEase: t1 must be <= t2');
    expect(() => parabolicEase(NaN, 0.4)).toThrow('parabolicEase: t1 must be finite');
    expect(() =>
      monotoneSpeedCurve([
        [0.5, 0.6],
        [0.4, 0.7],
      ]),
    ).toThrow('monotoneSpeedCurve: t must increase strictly');
    expect(() =>
      monotoneSpeedCurve([
        [0.4, 0.6],
        [0.5, 0.5],
      ]),
    ).toThrow('monotoneSpeedCurve: s must not decrease');
  });
});
