import { describe, expect, it } from 'vitest';
import { bezierSpline, continuityAt } from '../../src/math';
import { angleBetween, enforceJoint, jointVerdict } from '../../src/slides/bezier-composite';

const IDENTITY = 1e-12;
const P = [
  [-1.8, -0.6],
  [-1.5, 0.5],
  [-0.6, 0.7],
  [0, 0],
  [0.9, -0.3],
  [1.3, -0.6],
  [1.8, 0.5],
];

describe('enforceJoint', () => {
  it('free leaves the partner where it was', () => {
    expect(enforceJoint(P, 2, 'free')).toEqual(P);
  });

  it('mirrored gives a C1 joint', () => {
    const q = enforceJoint(P, 2, 'mirrored');
    const c = continuityAt(bezierSpline(q), 0.5);
    expect(c.k).toBeGreaterThanOrEqual(1);
    expect(jointVerdict(c).short).toBe('C1: smooth');
  });

  it('collinear keeps the partner distance and gives G1 but not C1', () => {
    const q = enforceJoint(P, 2, 'collinear');
    const d = (a: readonly number[], b: readonly number[]): number => Math.hypot(a[0]! - b[0]!, a[1]! - b[1]!);
    expect(Math.abs(d(q[4]!, q[3]!) - d(P[4]!, P[3]!))).toBeLessThan(IDENTITY);
    const c = continuityAt(bezierSpline(q), 0.5);
    expect(c.g1).toBe(true);
    expect(c.k).toBe(0);
  });

  it('moving the joint carries both neighbours', () => {
    const moved = P.map((p, i) => (i === 3 ? [0.2, 0.1] : p));
    const q = enforceJoint(moved, 3, 'free', P[3]);
    expect(Math.abs(q[2]![0]! - (P[2]![0]! + 0.2))).toBeLessThan(IDENTITY);
    expect(Math.abs(q[4]![1]! - (P[4]![1]! + 0.1))).toBeLessThan(IDENTITY);
  });

  it('a handle dragged onto the joint changes nothing and makes no NaN', () => {
    const onJoint = P.map((p, i) => (i === 2 ? [0, 0] : p));
    const q = enforceJoint(onJoint, 2, 'mirrored');
    expect(q.flat().every(Number.isFinite)).toBe(true);
    expect(q[4]).toEqual(P[4]);
  });
});

describe('angleBetween', () => {
  it('is 0 for zero vectors and 90 for perpendicular ones', () => {
    expect(angleBetween([0, 0], [1, 0])).toBe(0);
    expect(Math.abs(angleBetween([1, 0], [0, 2]) - 90)).toBeLessThan(IDENTITY);
  });
});
