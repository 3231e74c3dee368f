import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { sineEase, sketchScore } from '../../../src/math';
import { IDENTITY } from '../tolerances';

const v = (t: number): number => sineEase.velocity(t);
const T = [0, 0.25, 0.5, 0.75, 1];

/** An independent reference: the midpoint rule on 200 000 cells (error ~ h²·|f″|/24 ≈ 1e-11). */
function midpointRms(pts: readonly (readonly number[])[], f: (t: number) => number): number {
  const n = 200_000;
  const [a, b] = [pts[0]![0]!, pts[pts.length - 1]![0]!];
  let sum = 0;
  let j = 0;
  for (let k = 0; k < n; k++) {
    const t = a + ((b - a) * (k + 0.5)) / n;
    while (t > pts[j + 1]![0]!) j++;
    const [x0, y0] = pts[j] as [number, number];
    const [x1, y1] = pts[j + 1] as [number, number];
    sum += (y0 + ((y1 - y0) * (t - x0)) / (x1 - x0) - f(t)) ** 2;
  }
  return Math.sqrt(sum / n);
}

describe('sketchScore: a sketch of v(t) against the sine ease’s v = π/2 sin(πt)', () => {
  it('a flat sketch v = c scores sqrt(c² − 2c + π²/8) exactly (∫ sin = 2/π, ∫ sin² = 1/2)', () => {
    for (const c of [0, 1, Math.PI / 2, 1.8]) {
      const r = sketchScore(
        T.map((t) => [t, c]),
        v,
      );
      expect(Math.abs(r.rms - Math.sqrt(c * c - 2 * c + (Math.PI * Math.PI) / 8))).toBeLessThan(IDENTITY);
    }
    // v = 0: the largest error is the peak π/2 at t = 0.5
    const zero = sketchScore(
      T.map((t) => [t, 0]),
      v,
    );
    expect(zero.max).toBeCloseTo(Math.PI / 2, 12);
    expect(zero.at).toBe(0.5);
  });
  it('the true values at the five points leave only the straight lines’ error: 0.062, matching the midpoint rule', () => {
    const exact = T.map((t) => [t, v(t)]);
    const r = sketchScore(exact, v);
    expect(Math.abs(r.rms - midpointRms(exact, v))).toBeLessThan(1e-9);
    expect(r.rms).toBeGreaterThan(0.06);
    expect(r.rms).toBeLessThan(0.065);
  });
  it('any sketch (seeded): the same as the midpoint rule', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: 0, max: 1.8, noNaN: true }), { minLength: 5, maxLength: 5 }),
        (ys) => {
          const pts = T.map((t, i) => [t, ys[i]!]);
          expect(Math.abs(sketchScore(pts, v).rms - midpointRms(pts, v))).toBeLessThan(1e-9);
        },
      ),
      { seed: 17, numRuns: 20 },
    );
  });
  it('bad input is a RangeError naming the rule', () => {
    expect(() => sketchScore([[0, 1]], v)).toThrow(/at least 2/);
    expect(() =>
      sketchScore(
        [
          [0, 1],
          [0, 2],
        ],
        v,
      ),
    ).toThrow(/t increasing/);
    expect(() =>
      sketchScore(
        [
          [0, 1],
          [1, NaN],
        ],
        v,
      ),
    ).toThrow(/points\[1\]\[1\]/);
  });
});
