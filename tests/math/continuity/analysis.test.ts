import { describe, expect, it } from 'vitest';
import {
  bendingEnergy,
  bezierSpline,
  catmullRomSpline,
  continuityAt,
  curvature,
  lagrangeCurve,
  linearSpline,
} from '../../../src/math';
import { IDENTITY } from '../tolerances';

/** A quarter-circle-like Bézier: curvature compared to the closed form of the parabola below. */
describe('analysis', () => {
  it('curvature of the parabola (u, u²) is 2 at the vertex, in any dimension', () => {
    // the Bézier with controls (0,0), (1/3,0), (2/3,1/3), (1,1) is (u, u²)
    const c = bezierSpline([
      [0, 0, 0],
      [1 / 3, 0, 0],
      [2 / 3, 1 / 3, 0],
      [1, 1, 0],
    ]);
    expect(Math.abs(curvature(c, 0) - 2)).toBeLessThan(IDENTITY);
    const u = 0.5;
    expect(Math.abs(curvature(c, u) - 2 / (1 + 4 * u * u) ** 1.5)).toBeLessThan(IDENTITY);
    expect(
      curvature(
        linearSpline([
          [0, 0],
          [1, 1],
        ]),
        0.3,
      ),
    ).toBe(0);
    expect(
      curvature(
        linearSpline([
          [1, 1],
          [1, 1],
        ]),
        0.3,
      ),
    ).toBe(0); // zero speed: finite, not NaN
  });
  it('continuityAt reports jumps and k at joints, smooth inside a segment', () => {
    const c = catmullRomSpline([
      [0, 0],
      [1, 2],
      [3, 1],
      [4, 4],
    ]);
    const j = continuityAt(c, 1 / 3);
    expect(j.k).toBe(1);
    expect(j.jumps[2]).toBeGreaterThan(0.1);
    expect(continuityAt(c, 0.5).k).toBe(2);
    const kink = bezierSpline([
      [0, 0],
      [1, 1],
      [2, 1],
      [3, 0],
      [3, -1],
      [4, -1],
      [5, 0],
    ]);
    expect(continuityAt(kink, 0.5).g1).toBe(false);
    expect(continuityAt(lagrangeCurve([[0], [1], [0]]), 0.5).k).toBe(2);
  });
  it('bending energy of a straight line is 0, of x = 3u² − 2u³ is ∫(6 − 12u)² = 12', () => {
    expect(
      bendingEnergy(
        linearSpline([
          [0, 0],
          [1, 1],
          [2, 2],
        ]),
      ),
    ).toBe(0);
    const c = bezierSpline([[0], [0], [1], [1]]);
    expect(Math.abs(bendingEnergy(c) - 12)).toBeLessThan(IDENTITY);
  });
  it('rejects bad input', () => {
    expect(() => continuityAt(linearSpline([[0], [1]]), NaN)).toThrow('continuityAt: u must be finite');
  });
});
