import { describe, expect, it } from 'vitest';
import {
  bendingEnergy,
  catmullRomSpline,
  continuityAt,
  equallySpaced,
  hermiteSpline,
  largestError,
  naturalSpline,
  naturalSplineGraph,
  runge,
  solveLinear,
} from '../../../src/math';
import type { Point } from '../../../src/math';
import { IDENTITY } from '../tolerances';

const pts: Point[] = [
  [0, 0],
  [1, 2],
  [3, 1],
  [4, 4],
  [6, 3],
  [7, 0],
];

describe('naturalSpline', () => {
  it('passes exactly through the points', () => {
    const c = naturalSpline(pts);
    pts.forEach((p, i) => expect(c.at(i / (pts.length - 1))).toEqual(p));
  });
  it('is C2 at every joint with P″ = 0 at both ends', () => {
    const c = naturalSpline(pts);
    for (let i = 1; i < pts.length - 1; i++) expect(continuityAt(c, i / (pts.length - 1)).k).toBe(2);
    for (const v of [...c.derivative(0, 2), ...c.derivative(1, 2)])
      expect(Math.abs(v)).toBeLessThan(IDENTITY);
  });
  it('has less bending energy than the Catmull-Rom spline through the same points', () => {
    expect(bendingEnergy(naturalSpline(pts))).toBeLessThan(bendingEnergy(catmullRomSpline(pts)));
  });
  it('bending energy is exact for a cubic: ∫(6u)² du on one segment = 12', () => {
    // one Hermite segment of x(u) = u³: P(0)=0, P(1)=1, P′(0)=0, P′(1)=3 -> ∫(6u)² = 12
    expect(Math.abs(bendingEnergy(hermiteSpline([[0], [1]], [[0], [3]])) - 12)).toBeLessThan(IDENTITY);
    expect(bendingEnergy(naturalSpline([[0], [1]]))).toBe(0);
  });
  it('two points give the straight line', () => {
    const c = naturalSpline([
      [0, 0],
      [2, 2],
    ]);
    expect(c.at(0.25)).toEqual([0.5, 0.5]);
  });
  it('rejects bad input', () => {
    expect(() => naturalSpline([[0, 0]])).toThrow('naturalSpline: needs at least 2 points, got 1');
  });
});

/**
 * Independent reference: the natural cubic spline in x itself, with equal spacing h: M_{i−1} + 4M_i + M_{i+1}
 * = 6(y_{i+1} − 2y_i + y_{i−1})/h², M_0 = M_n = 0, solved as a dense system, then the textbook S(x).
 */
function splineInX(xs: readonly number[], ys: readonly number[]): (x: number) => number {
  const n = xs.length - 1;
  const h = (xs[n]! - xs[0]!) / n;
  const A = xs.map((_, i) =>
    xs.map((_, j) => (i === 0 || i === n ? (i === j ? 1 : 0) : i === j ? 4 : Math.abs(i - j) === 1 ? 1 : 0)),
  );
  const b = ys.map((y, i) => [i === 0 || i === n ? 0 : (6 * (ys[i + 1]! - 2 * y + ys[i - 1]!)) / (h * h)]);
  const M = solveLinear(A, b, 'test').map((r) => r[0]!);
  return (x) => {
    const i = Math.min(n - 1, Math.max(0, Math.floor((x - xs[0]!) / h)));
    const [a, c] = [xs[i + 1]! - x, x - xs[i]!];
    return (
      (M[i]! * a ** 3 + M[i + 1]! * c ** 3) / (6 * h) +
      (ys[i]! / h - (M[i]! * h) / 6) * a +
      (ys[i + 1]! / h - (M[i + 1]! * h) / 6) * c
    );
  };
}

describe('naturalSplineGraph', () => {
  it('is the natural spline in x, through the knots', () => {
    const knots = equallySpaced(8);
    const ys = knots.map(runge);
    const g = naturalSplineGraph(knots, ys);
    const ref = splineInX(knots, ys);
    knots.forEach((x, i) => expect(Math.abs(g(x) - ys[i]!)).toBeLessThan(IDENTITY));
    expect(g(-1)).toBe(ys[0]);
    expect(g(1)).toBe(ys[8]);
    for (let i = 0; i <= 100; i++) expect(Math.abs(g(-1 + i / 50) - ref(-1 + i / 50))).toBeLessThan(IDENTITY);
  });
  it('follows the Runge bell far closer than the degree-8 polynomial (error < 0.1, P8: 1.045)', () => {
    const knots = equallySpaced(8);
    expect(largestError(runge, naturalSplineGraph(knots, knots.map(runge))).error).toBeLessThan(0.1);
  });
  it('clamps x outside the knots and rejects unequal spacing', () => {
    const g = naturalSplineGraph([0, 1, 2], [0, 1, 0]);
    expect(g(-5)).toBe(0);
    expect(g(9)).toBe(0);
    expect(() => naturalSplineGraph([0, 1, 3], [0, 1, 0])).toThrow(
      'naturalSplineGraph: xs must be equally spaced, xs[1] = 1 is not',
    );
    expect(() => naturalSplineGraph([0, 1], [0])).toThrow(
      'naturalSplineGraph: needs one y per x, got 1 ys for 2 xs',
    );
    expect(() => naturalSplineGraph([1, 0], [0, 1])).toThrow(
      'naturalSplineGraph: xs must increase, got x0 = 1 and xn = 0',
    );
  });
});
