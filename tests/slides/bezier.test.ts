import { describe, expect, it } from 'vitest';
import { bezierSpline } from '../../src/math';
import { deCasteljau, slopeText } from '../../src/slides/bezier';

/** Three rounds of lerps against the matrix form: equal up to rounding. */
const IDENTITY = 1e-12;
const P = [
  [-1.5, -0.7],
  [-0.9, 0.8],
  [0.7, 0.9],
  [1.5, -0.5],
];

describe('deCasteljau', () => {
  it('lands on the Bézier curve of src/math at every u', () => {
    const curve = bezierSpline(P);
    for (let i = 0; i <= 20; i++) {
      const u = i / 20;
      const [l1, l2, q] = deCasteljau(P, u);
      expect(l1).toHaveLength(3);
      expect(l2).toHaveLength(2);
      const c = curve.at(u);
      expect(Math.hypot(q[0]! - c[0]!, q[1]! - c[1]!)).toBeLessThan(IDENTITY);
    }
  });

  it('is exact at the ends', () => {
    expect(deCasteljau(P, 0)[2]).toEqual(P[0]);
    expect(deCasteljau(P, 1)[2]).toEqual(P[3]);
  });
});

describe('slopeText', () => {
  it('never shows Infinity or NaN', () => {
    expect(slopeText([0, 1])).toBe('vertical');
    expect(slopeText([0, 0])).toBe('none (p1 = p2)');
    expect(slopeText([2, 1])).toBe('0.50');
  });
});
