import { describe, expect, it } from 'vitest';
import { equallySpaced, lagrange, largestError, runge } from '../../../src/math';
import { IDENTITY, SAMPLING } from '../tolerances';

/** Independent interpolant: Newton's divided differences (not the barycentric form of src/math). */
function newton(xs: readonly number[]): (x: number) => number {
  const c = xs.map(runge);
  for (let k = 1; k < xs.length; k++)
    for (let i = xs.length - 1; i >= k; i--) c[i] = (c[i]! - c[i - 1]!) / (xs[i]! - xs[i - k]!);
  return (x) => c.reduceRight((v, ci, i) => (i === c.length - 1 ? ci : v * (x - xs[i]!) + ci), 0);
}

/** Independent maximum: 20 000 samples, then golden-section search around the best one. */
function denseMax(e: (x: number) => number): number {
  let bx = -1;
  for (let i = 0; i <= 20000; i++) {
    const x = -1 + i / 10000;
    if (e(x) > e(bx)) bx = x;
  }
  let [a, b] = [Math.max(-1, bx - 2e-4), Math.min(1, bx + 2e-4)];
  for (let k = 0; k < 80; k++) {
    const m1 = b - 0.618 * (b - a);
    const m2 = a + 0.618 * (b - a);
    if (e(m1) > e(m2)) b = m2;
    else a = m1;
  }
  return e((a + b) / 2);
}

const interpolantError = (n: number): number => {
  const p = newton(equallySpaced(n));
  return denseMax((x) => Math.abs(p(x) - runge(x)));
};

describe("Runge's example", () => {
  it('the bell is 1 at 0 and 1/26 at ±1, exactly', () => {
    expect(runge(0)).toBe(1);
    expect(runge(1)).toBe(1 / 26);
    expect(runge(-1)).toBe(1 / 26);
  });
  it('spaces knots evenly with exact ends, on [−1, 1] or any [a, b]', () => {
    const k = equallySpaced(8);
    expect(k).toHaveLength(9);
    expect([k[0], k[4], k[8]]).toEqual([-1, 0, 1]);
    k.forEach((x, i) => expect(Math.abs(x - (-1 + i / 4))).toBeLessThan(IDENTITY));
    expect(equallySpaced(3, 0.1, 0.7)).toEqual([0.1, 0.1 + 0.6 / 3, 0.1 + 1.2 / 3, 0.7]);
  });
  it('the degree-10 and degree-20 interpolants miss by the published 1.9156 and 59.8223 (4 decimals)', () => {
    const fourDecimals = (x: number): number => Math.trunc(x * 1e4) / 1e4;
    expect(fourDecimals(interpolantError(10))).toBe(1.9156);
    expect(fourDecimals(interpolantError(20))).toBe(59.8223);
  });
  it('the error grows with the degree: from n = 8 on it about doubles with every two degrees', () => {
    const errors = [2, 4, 6, 8, 10, 12, 14, 16, 18, 20].map(interpolantError);
    for (let i = 2; i < errors.length; i++) expect(errors[i]!).toBeGreaterThan(errors[i - 1]!);
    for (let i = 4; i < errors.length; i++) {
      const ratio = errors[i]! / errors[i - 1]!;
      expect(ratio).toBeGreaterThan(1.8);
      expect(ratio).toBeLessThan(2.1);
    }
  });
  it('largestError finds the P8 and P10 maxima near the ends (the slide: 1.045 near x = ±0.92)', () => {
    for (const n of [8, 10]) {
      const knots = equallySpaced(n);
      const P = lagrange(
        knots,
        knots.map((x) => [runge(x)]),
      );
      const e = largestError(runge, (x) => P(x)[0]!);
      const reference = interpolantError(n);
      expect(e.error).toBeLessThanOrEqual(reference + IDENTITY);
      expect(reference - e.error).toBeLessThan(SAMPLING);
      expect(Math.abs(e.value - runge(e.x))).toBe(e.error);
      expect(Math.abs(e.x)).toBeGreaterThan(0.9);
      expect(e.x).toBeLessThan(0); // symmetric maxima: the first one scanned wins
    }
  });
  it('rejects bad input, naming function, argument and rule', () => {
    expect(() => equallySpaced(0)).toThrow('equallySpaced: n must be an integer >= 1, got 0');
    expect(() => equallySpaced(4, 1, -1)).toThrow('equallySpaced: a must be <= b, got a = 1 > b = -1');
    expect(() => largestError(runge, runge, 0)).toThrow(
      'largestError: samples must be an integer >= 1, got 0',
    );
  });
});
