import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  arcLength,
  arcLengthAt,
  arcLengthTable,
  bezierSpline,
  catmullRomSpline,
  linearSpline,
  lookupSteps,
  preciseArcLengthTable,
  uAtArcLength,
} from '../../src/math';
import { IDENTITY } from './tolerances';

/** Relative accuracy of the precise arc length. */
const PRECISE = 1e-12;

describe('arc length', () => {
  it('the Bézier (0,0),(0,1),(1,1),(1,0) has length exactly 2: its speed is 3(1 − 2u + 2u²)', () => {
    const b = bezierSpline([[0, 0], [0, 1], [1, 1], [1, 0]]);
    // independent check: Simpson on the closed-form speed, 20000 intervals
    const speed = (u: number): number => Math.hypot(6 * u - 6 * u * u, 3 - 6 * u);
    let simpson = 0;
    const N = 20000;
    for (let i = 0; i < N; i++) {
      const a = i / N;
      const c = (i + 1) / N;
      simpson += ((c - a) / 6) * (speed(a) + 4 * speed((a + c) / 2) + speed(c));
    }
    expect(Math.abs(simpson - 2)).toBeLessThan(1e-12);
    expect(Math.abs(arcLength(b) - 2)).toBeLessThan(2 * PRECISE);
    expect(Math.abs(arcLength(b, 0, 0.5) - 1)).toBeLessThan(2 * PRECISE);
    expect(Math.abs(arcLength(b, 0.5, 0) + 1)).toBeLessThan(2 * PRECISE);
  });
  it('a plain function works (finite differences): the unit circle quarter is π/2', () => {
    const quarter = (u: number) => [Math.cos((u * Math.PI) / 2), Math.sin((u * Math.PI) / 2)];
    expect(Math.abs(arcLength(quarter) - Math.PI / 2)).toBeLessThan(1e-9);
    expect(Math.abs(arcLengthTable(quarter, 1).length - Math.SQRT2)).toBeLessThan(IDENTITY);
  });
  it('chord sums worked out by hand for a small table', () => {
    // polyline (0,0) -> (3,4) -> (3,10): samples at u = 0, 1/4, ..., 1
    const t = arcLengthTable(linearSpline([[0, 0], [3, 4], [3, 10]]), 4);
    expect(Array.from(t.u)).toEqual([0, 0.25, 0.5, 0.75, 1]);
    expect(Array.from(t.s)).toEqual([0, 2.5, 5, 8, 11]);
    expect(t.length).toBe(11);
    expect(uAtArcLength(t, 6.5)).toBe(0.625);
    expect(uAtArcLength(t, 6.5, 'nearest')).toBe(0.5);
    expect(uAtArcLength(t, 7, 'nearest')).toBe(0.75);
    expect(uAtArcLength(t, -1)).toBe(0);
    expect(uAtArcLength(t, 99)).toBe(1);
    expect(arcLengthAt(t, 0.625)).toBe(6.5);
    expect(lookupSteps(t, 6.5)).toEqual([{ lo: 0, hi: 4 }, { lo: 2, hi: 4 }, { lo: 2, hi: 3 }]);
  });
  it('the table length error shrinks about 4× per doubling of N', () => {
    const c = catmullRomSpline([[0, 0, 0], [1, 2, 0.5], [3, 2.5, -1], [4, 0.5, 0], [6, 1, 2]]);
    const L = arcLength(c);
    const errs = [16, 32, 64, 128, 256].map((n) => L - arcLengthTable(c, n).length);
    for (let i = 1; i < errs.length; i++) {
      const ratio = errs[i - 1]! / errs[i]!;
      expect(ratio).toBeGreaterThan(3.5);
      expect(ratio).toBeLessThan(4.5);
    }
  });
  it('zero-length curves are ordinary: finite u', () => {
    const t = arcLengthTable(linearSpline([[1, 1], [1, 1]]), 8);
    expect(t.length).toBe(0);
    expect(uAtArcLength(t, 0.5)).toBe(0);
    expect(arcLength(linearSpline([[1, 1], [1, 1]]))).toBe(0);
  });
  it('property: arcLengthAt(uAtArcLength(s)) ≈ s, every mode finite, over random curves with coincident points', () => {
    const coord = fc.oneof(fc.constant(0), fc.constant(1), fc.double({ min: -100, max: 100, noNaN: true }));
    const point = fc.array(coord, { minLength: 3, maxLength: 3 });
    fc.assert(
      fc.property(fc.array(point, { minLength: 2, maxLength: 6 }), fc.double({ min: -0.2, max: 1.2, noNaN: true }), (p, x) => {
        const c = catmullRomSpline(p);
        const t = arcLengthTable(c, 64);
        const s = x * t.length;
        const sc = Math.min(Math.max(s, 0), t.length);
        const u = uAtArcLength(t, s);
        expect(Number.isFinite(u)).toBe(true);
        expect(Math.abs(arcLengthAt(t, u) - sc)).toBeLessThanOrEqual(1e-9 * Math.max(1, t.length));
        const pt = preciseArcLengthTable(c, 64);
        for (const mode of ['nearest', 'linear', 'cubic'] as const) {
          const v = uAtArcLength(pt, x * pt.length, mode);
          expect(v >= 0 && v <= 1).toBe(true);
        }
      }),
      { seed: 42, numRuns: 200 },
    );
  });
  it('rejects bad input', () => {
    const c = linearSpline([[0], [1]]);
    expect(() => arcLengthTable(c, 0)).toThrow('arcLengthTable: samples must be an integer >= 1, got 0');
    expect(() => uAtArcLength(arcLengthTable(c, 2), NaN)).toThrow('uAtArcLength: s must be finite');
    expect(() => arcLength(c, 0, Infinity)).toThrow('arcLength: u1 must be finite');
    expect(() => arcLength({} as never)).toThrow('arcLength: curve must be a Curve or a function of u');
  });
});
