import { describe, expect, it } from 'vitest';
import {
  constantSpeed,
  cssLinear,
  cubicBezierAt,
  cubicBezierFit,
  monotoneSpeedCurve,
  parabolicEase,
  sineEase,
  sineLinearEase,
  type SpeedProfile,
} from '../../../src/math';

const PROFILES: [string, SpeedProfile][] = [
  ['constant', constantSpeed],
  ['sine', sineEase],
  ['sine + linear', sineLinearEase(0.25, 0.7)],
  ['parabolic', parabolicEase(0.3, 0.7)],
  [
    'designer',
    monotoneSpeedCurve([
      [0.3, 0.08],
      [0.55, 0.55],
      [0.8, 0.85],
    ]),
  ],
];

/** Parse linear(): an independent evaluator of the CSS syntax (stops with optional percentages). */
function evalLinear(css: string, t: number): number {
  const parts = css
    .slice('linear('.length, -1)
    .split(',')
    .map((s) => s.trim().split(/\s+/));
  const pts = parts.map(
    ([v, p], i) => [p ? parseFloat(p) / 100 : i === 0 ? 0 : 1, parseFloat(v!)] as [number, number],
  );
  for (let i = 1; i < pts.length; i++) {
    const [a, b] = [pts[i - 1]!, pts[i]!];
    if (t <= b[0]) return a[1] + ((t - a[0]) / (b[0] - a[0] || 1)) * (b[1] - a[1]);
  }
  return 1;
}

describe('cssLinear', () => {
  for (const [name, p] of PROFILES) {
    it(`${name}: distance error ≤ 1e-3 at 10001 t, parsed back from the CSS text`, () => {
      const r = cssLinear(p);
      expect(r.css).toMatch(/^linear\(0, .*1\)$|^linear\(0, 1\)$/);
      let worst = 0;
      for (let i = 0; i <= 10000; i++)
        worst = Math.max(worst, Math.abs(evalLinear(r.css, i / 10000) - p.distance(i / 10000)));
      expect(worst).toBeLessThanOrEqual(1e-3);
      expect(r.maxError).toBeLessThanOrEqual(1e-3);
      expect(r.css).not.toMatch(/e-|NaN/);
    });
  }
  it('constant speed is one straight stop pair; a tighter tolerance needs more stops', () => {
    expect(cssLinear(constantSpeed).css).toBe('linear(0, 1)');
    expect(cssLinear(sineEase, 1e-4).stops).toBeGreaterThan(cssLinear(sineEase, 1e-3).stops);
    expect(() => cssLinear(sineEase, 0)).toThrow(/cssLinear: tolerance/);
  });
});

describe('cubicBezierAt', () => {
  it('is the identity for the linear control points and exact at the ends', () => {
    for (const x of [0, 0.1, 0.37, 0.5, 0.9, 1])
      expect(cubicBezierAt(1 / 3, 1 / 3, 2 / 3, 2 / 3, x)).toBeCloseTo(x, 10);
    expect(cubicBezierAt(0.42, 0, 0.58, 1, 0.5)).toBeCloseTo(0.5, 10);
  });
});

describe('cubicBezierFit', () => {
  it('fits the sine ease within 0.02 (it is close to ease-in-out) and states its error', () => {
    const r = cubicBezierFit(sineEase);
    expect(r.maxError).toBeLessThan(0.02);
    expect(r.css).toMatch(/^cubic-bezier\(/);
    // the stated error is the real one, at 10001 t
    let worst = 0;
    for (let i = 0; i <= 10000; i++)
      worst = Math.max(
        worst,
        Math.abs(cubicBezierAt(...r.controls, i / 10000) - sineEase.distance(i / 10000)),
      );
    expect(Math.abs(worst - r.maxError)).toBeLessThan(1e-4);
  });
  it('fits constant speed exactly', () => {
    expect(cubicBezierFit(constantSpeed).maxError).toBeLessThan(1e-3);
  });
});
