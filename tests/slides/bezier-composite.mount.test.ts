import { describe, expect, it } from 'vitest';
import { bezierSpline, continuityAt, enforceJoint } from '../../src/math';
import { angleBetween, jointVerdict } from '../../src/slides/bezier-composite.mount';
import { IDENTITY } from '../math/tolerances';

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
    expect(jointVerdict(continuityAt(bezierSpline(enforceJoint(P, 2, 'mirrored')), 0.5)).short).toBe('C1: smooth');
    expect(jointVerdict(continuityAt(bezierSpline(enforceJoint(P, 2, 'collinear')), 0.5)).short).toBe('G1 only');
    expect(jointVerdict(continuityAt(bezierSpline(P), 0.5)).short).toBe('kink!');
  });
});

describe('angleBetween', () => {
  it('is 0 for zero vectors and 90 for perpendicular ones', () => {
    expect(angleBetween([0, 0], [1, 0])).toBe(0);
    expect(Math.abs(angleBetween([1, 0], [0, 2]) - 90)).toBeLessThan(IDENTITY);
  });
});
