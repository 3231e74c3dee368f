import { describe, expect, it } from 'vitest';
import { bendingEnergy, catmullRomSpline, continuityAt, hermiteSpline, naturalSpline } from '../../src/math';
import type { Point } from '../../src/math';
import { IDENTITY } from './tolerances';

const pts: Point[] = [[0, 0], [1, 2], [3, 1], [4, 4], [6, 3], [7, 0]];

describe('naturalSpline', () => {
  it('passes exactly through the points', () => {
    const c = naturalSpline(pts);
    pts.forEach((p, i) => expect(c.at(i / (pts.length - 1))).toEqual(p));
  });
  it('is C2 at every joint with P″ = 0 at both ends', () => {
    const c = naturalSpline(pts);
    for (let i = 1; i < pts.length - 1; i++) expect(continuityAt(c, i / (pts.length - 1)).k).toBe(2);
    for (const v of [...c.derivative(0, 2), ...c.derivative(1, 2)]) expect(Math.abs(v)).toBeLessThan(IDENTITY);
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
    const c = naturalSpline([[0, 0], [2, 2]]);
    expect(c.at(0.25)).toEqual([0.5, 0.5]);
  });
  it('rejects bad input', () => {
    expect(() => naturalSpline([[0, 0]])).toThrow('naturalSpline: needs at least 2 points, got 1');
  });
});
