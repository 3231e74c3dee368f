import { describe, expect, it } from 'vitest';
import { lagrange } from '../../src/math';
import { equallySpaced, largestError, runge, splineGraph } from '../../src/slides/lagrange-wiggle';

/** Dense sampling (2000 intervals) finds the maximum to about this much. */
const SAMPLING = 1e-3;
const ROUNDING = 1e-12;

describe('lagrange-wiggle helpers', () => {
  it('spaces knots evenly with exact ends', () => {
    const k = equallySpaced(8);
    expect(k[0]).toBe(-1);
    expect(k[8]).toBe(1);
    expect(k).toHaveLength(9);
  });

  it('finds the classic P8 error on the Runge function (about 1.045 near x = ±0.94)', () => {
    const knots = equallySpaced(8);
    const P = lagrange(knots, knots.map((x) => [runge(x)]));
    const e = largestError(runge, (x) => P(x)[0]!);
    expect(Math.abs(e.error - 1.045)).toBeLessThan(0.01);
    expect(Math.abs(Math.abs(e.x) - 0.94)).toBeLessThan(0.02);
  });

  it('reads the natural spline as a graph through the knots, far closer than P8', () => {
    const knots = equallySpaced(8);
    const ys = knots.map(runge);
    const g = splineGraph(knots, ys);
    knots.forEach((x, i) => expect(Math.abs(g(x) - ys[i]!)).toBeLessThan(ROUNDING));
    expect(largestError(runge, g).error).toBeLessThan(0.1 + SAMPLING);
  });
});
