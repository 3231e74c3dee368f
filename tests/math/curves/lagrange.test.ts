import { describe, expect, it } from 'vitest';
import { lagrange, lagrangeCoefficients, lagrangeCurve, naturalSpline, vandermonde } from '../../../src/math';
import { IDENTITY, POWER_FORM_DERIVATIVE, SAMPLING } from '../tolerances';

const runge = (x: number): number => 1 / (1 + 25 * x * x);

/** Largest |p(x) − runge(x)| on a fine grid of [−1, 1]. */
function maxError(p: (x: number) => number): number {
  let e = 0;
  for (let k = 0; k <= 2000; k++) {
    const x = -1 + k / 1000;
    e = Math.max(e, Math.abs(p(x) - runge(x)));
  }
  return e;
}

describe('lagrange', () => {
  it('the quadratic through three points, solved by hand', () => {
    // x(u) = a u² + b u + c through (0, 1), (1, 3), (2, 7): c = 1, a + b = 2, 4a + 2b = 6 -> a = 1, b = 1
    const { coefficients, matrix } = lagrangeCoefficients([0, 1, 2], [[1], [3], [7]]);
    expect(matrix).toEqual([
      [0, 0, 1],
      [1, 1, 1],
      [4, 2, 1],
    ]);
    [1, 1, 1].forEach((v, i) => expect(Math.abs(coefficients[0]![i]! - v)).toBeLessThan(IDENTITY));
    const p = lagrange([0, 1, 2], [[1], [3], [7]]);
    expect(Math.abs(p(0.5)[0]! - 1.75)).toBeLessThan(IDENTITY);
    expect(Math.abs(p(3)[0]! - 13)).toBeLessThan(IDENTITY);
  });
  it('is exact at the knots (bit for bit) in every dimension', () => {
    const knots = [0.1, 0.35, 0.6, 0.9];
    const values = [
      [0.3, -1],
      [0.7, 2],
      [1e-17, 0.1],
      [5, 4],
    ];
    const p = lagrange(knots, values);
    knots.forEach((x, i) => expect(p(x)).toEqual(values[i]));
    expect(vandermonde([2, 3])).toEqual([
      [2, 1],
      [3, 1],
    ]);
  });
  it('Runge: error grows with degree P2 → P8 with equally spaced knots, a spline stays close', () => {
    const errors = [2, 4, 6, 8].map((deg) => {
      const knots = Array.from({ length: deg + 1 }, (_, i) => -1 + (2 * i) / deg);
      const p = lagrange(
        knots,
        knots.map((x) => [runge(x)]),
      );
      return maxError((x) => p(x)[0]!);
    });
    // Measured: P2 0.646, P4 0.438, P6 0.617, P8 1.045. The error is not monotone from P2 to P4 (P2
    // simply misses the peak); from P4 on it grows with the degree, and P8 overshoots by more than 1.
    const expected = [0.6462, 0.4384, 0.6169, 1.0452];
    errors.forEach((e, i) => expect(Math.abs(e - expected[i]!)).toBeLessThan(SAMPLING));
    expect(errors[2]!).toBeGreaterThan(errors[1]!);
    expect(errors[3]!).toBeGreaterThan(errors[2]!);
    expect(errors[3]!).toBeGreaterThan(1);
    const knots = Array.from({ length: 9 }, (_, i) => -1 + i / 4);
    const spline = naturalSpline(knots.map((x) => [x, runge(x)]));
    let e = 0;
    for (let k = 0; k <= 800; k++) {
      const [x, y] = spline.at(k / 800) as [number, number];
      e = Math.max(e, Math.abs(y - runge(x)));
    }
    expect(e).toBeLessThan(0.1);
    expect(e).toBeLessThan(errors[3]! / 10);
  });
  it('lagrangeCurve passes through points at u = i/(m − 1), one segment, exact derivatives', () => {
    const pts = [
      [0, 0],
      [1, 2],
      [3, 1],
      [4, 4],
    ];
    const c = lagrangeCurve(pts);
    expect(c.segments).toBe(1);
    pts.forEach((p, i) => expect(c.at(i / 3)).toEqual(p));
    // compare with the power form from lagrangeCoefficients
    const { coefficients } = lagrangeCoefficients(c.knots, pts);
    const u = 0.37;
    const [a, b, cc] = coefficients[0]! as [number, number, number, number];
    expect(Math.abs(c.derivative(u, 1)[0]! - (3 * a * u * u + 2 * b * u + cc))).toBeLessThan(
      POWER_FORM_DERIVATIVE[1]!,
    );
    expect(Math.abs(c.derivative(u, 2)[0]! - (6 * a * u + 2 * b))).toBeLessThan(POWER_FORM_DERIVATIVE[2]!);
    expect(Math.abs(c.derivative(u, 3)[0]! - 6 * a)).toBeLessThan(POWER_FORM_DERIVATIVE[3]!);
    expect(c.derivative(u, 4)).toEqual([0, 0]);
    // the allocation-free variant gives the same numbers, bit for bit, into the buffer it is given
    const out = new Float64Array(2);
    for (const order of [0, 1, 2, 3, 4, 7]) {
      expect(c.derivativeInto(u, order, out)).toBe(out);
      expect([...out]).toEqual(c.derivative(u, order));
    }
    expect(() => c.derivativeInto(u, -1, out)).toThrow('derivative: order must be an integer >= 0, got -1');
  });
  it('a hair from a knot (5e-324: w/diff overflows) gives the knot value, never NaN', () => {
    const c = lagrangeCurve([[0], [1], [0], [2], [0], [1], [0]]);
    expect(c.at(5e-324)).toEqual([0]);
    expect(c.at(1e-310)[0]).toBe(0);
    expect(Number.isFinite(c.at(1 / 6 + 2 ** -55)[0]!)).toBe(true);
  });

  it('rejects bad input', () => {
    expect(() => lagrange([0, 1, NaN], [[0], [1], [2]])).toThrow('lagrange: knots[2] is not finite');
    expect(() => lagrange([0, 1, 0], [[0], [1], [2]])).toThrow('lagrange: knots[0] and knots[2] are equal');
    expect(() => lagrange([0, 1], [[0]])).toThrow(
      'lagrange: needs one value per knot, got 1 values for 2 knots',
    );
    expect(() => lagrange([0, 1], [[0], [1, 2]])).toThrow('lagrange: values[1] has dimension 2, expected 1');
    expect(() => lagrange([0, 1], [[0], [1]])(NaN)).toThrow('lagrange: x must be finite');
    expect(() => lagrangeCurve([[1]])).toThrow('lagrangeCurve: needs at least 2 points, got 1');
  });
});

describe('barycentricEvalInto', () => {
  it('gives exactly what barycentricEval gives, into any buffer, and the knot values exactly at knots', async () => {
    const { barycentricEval, barycentricEvalInto, barycentricWeights } =
      await import('../../../src/math/curves/lagrange');
    const knots = [0, 0.2, 0.5, 0.7, 1];
    const values = [
      [1, -2, 3],
      [0.5, 0.25, -1],
      [-3, 4, 0.125],
      [2, 2, 2],
      [0, -1, 7],
    ];
    const w = barycentricWeights(knots);
    const out = new Float64Array(5);
    let seed = 7;
    const rand = (): number => ((seed = (seed * 16807) % 2147483647) - 1) / 2147483646;
    for (let i = 0; i < 200; i++) {
      const x = rand() * 1.4 - 0.2;
      barycentricEvalInto(knots, w, values, x, out, 2);
      expect([...out.subarray(2)]).toEqual(barycentricEval(knots, w, values, x));
    }
    knots.forEach((k, i) =>
      expect([...barycentricEvalInto(knots, w, values, k, new Float64Array(3))]).toEqual(values[i]),
    );
  });
});
