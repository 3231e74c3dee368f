import { describe, expect, it } from 'vitest';
import { bezierSpline, continuityAt, enforceJoint } from '../../../src/math';
import { KINK_DEGREES, angleBetween, jointVerdict } from '../../../src/slides/bezier-composite/mount';
import { IDENTITY } from '../../math/tolerances';

const P = [
  [-1.8, -0.6],
  [-1.5, 0.5],
  [-0.6, 0.7],
  [0, 0],
  [0.9, -0.3],
  [1.3, -0.6],
  [1.8, 0.5],
];

describe('jointVerdict', () => {
  it('reads continuityAt in words: C1, G1 only, a kink', () => {
    expect(jointVerdict(continuityAt(bezierSpline(enforceJoint(P, 2, 'mirrored')), 0.5)).short).toBe(
      'C1: smooth',
    );
    expect(jointVerdict(continuityAt(bezierSpline(enforceJoint(P, 2, 'collinear')), 0.5)).short).toBe(
      'G1 only',
    );
    expect(jointVerdict(continuityAt(bezierSpline(P), 0.5)).short).toBe('kink!');
  });
  it(`flags a kink only from ${KINK_DEGREES}°: p5 turned 1.1° off the line through p3, p4 is no kink, 3.5° is`, () => {
    const turned = (deg: number): number[][] => {
      const a = (deg * Math.PI) / 180;
      const [x, y] = [0.6, -0.7]; // p5 − p4 of the mirrored joint, p3 − p4 = (−0.6, 0.7)
      return P.map((q, i) =>
        i === 4
          ? [x * Math.cos(a) - y * Math.sin(a), x * Math.sin(a) + y * Math.cos(a)]
          : i === 2
            ? [-0.6, 0.7]
            : q,
      );
    };
    for (const [deg, kink] of [
      [1.1, false],
      [2.9, false],
      [3.5, true],
    ] as const) {
      const c = continuityAt(bezierSpline(turned(deg)), 0.5);
      expect(Math.abs(angleBetween(c.left[1]!, c.right[1]!) - deg)).toBeLessThan(1e-9);
      expect(jointVerdict(c).kink).toBe(kink);
      expect(jointVerdict(c).short).toBe(kink ? 'kink!' : '');
    }
  });
});

describe('angleBetween', () => {
  it('is 0 for zero vectors and 90 for perpendicular ones', () => {
    expect(angleBetween([0, 0], [1, 0])).toBe(0);
    expect(Math.abs(angleBetween([1, 0], [0, 2]) - 90)).toBeLessThan(IDENTITY);
  });
});
