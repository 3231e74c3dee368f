import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { bezierSpline, c1Partner, c2Targets, continuityAt, enforceJoint, g1Partner } from '../../../src/math';
import { IDENTITY } from '../tolerances';

/** The composite slide's controls p1..p7, joint p4 at index 3. */
const P = [
  [-1.8, -0.6],
  [-1.5, 0.5],
  [-0.6, 0.7],
  [0, 0],
  [0.9, -0.3],
  [1.3, -0.6],
  [1.8, 0.5],
];
const dist = (a: readonly number[], b: readonly number[]): number =>
  Math.hypot(...a.map((x, d) => x - b[d]!));
/** continuityAt of the two-segment spline at its joint: the independent judge. */
const judge = (p: readonly (readonly number[])[]) => continuityAt(bezierSpline(p), 0.5);
const replace = (p: readonly (readonly number[])[], i: number, q: readonly number[]) =>
  p.map((x, j) => (j === i ? q : x));

const coord = fc.double({ min: -10, max: 10, noNaN: true });
const point = fc.tuple(coord, coord);
/** Seven controls with p3 and p5 clear of the joint p4 (tangents with a direction on both sides). */
const controls = fc
  .array(point, { minLength: 7, maxLength: 7 })
  .filter((p) => dist(p[2]!, p[3]!) > 0.1 && dist(p[4]!, p[3]!) > 0.1);

describe('Bézier joint rules, judged by continuityAt', () => {
  it('property: c1Partner makes the joint C1, g1Partner G1 with p5 at its old distance, c2Targets C2', () => {
    fc.assert(
      fc.property(controls, (p) => {
        const c1 = replace(p, 4, c1Partner(p[2]!, p[3]!));
        expect(judge(c1).k).toBeGreaterThanOrEqual(1);
        const g1 = replace(p, 4, g1Partner(p[2]!, p[3]!, p[4]!));
        expect(judge(g1).g1).toBe(true);
        expect(Math.abs(dist(g1[4]!, p[3]!) - dist(p[4]!, p[3]!))).toBeLessThan(IDENTITY * 100);
        const { p5, p6 } = c2Targets(p[1]!, p[2]!, p[3]!);
        expect(judge(replace(replace(p, 4, p5), 5, p6)).k).toBe(2);
      }),
      { seed: 20261214, numRuns: 300 },
    );
  });
  it('G1 is not C1 when the legs differ, and C2 is the lecture formula p6 = p2 + 4(p4 − p3)', () => {
    const g1 = replace(P, 4, g1Partner(P[2]!, P[3]!, P[4]!));
    expect(judge(g1).k).toBe(0);
    expect(c2Targets([1, 2], [3, 5], [4, 4])).toEqual({ p5: [5, 3], p6: [5, -2] });
  });
  it('with p3 on p4 there is no direction: g1Partner leaves p5 where it was', () => {
    expect(g1Partner([1, 1], [1, 1], [2, 3])).toEqual([2, 3]);
  });
});

describe('enforceJoint (the composite slide behaviour)', () => {
  it('free leaves the partner where it was', () => {
    expect(enforceJoint(P, 2, 'free')).toEqual(P);
  });
  it('mirrored gives a C1 joint, from either side', () => {
    expect(judge(enforceJoint(P, 2, 'mirrored')).k).toBeGreaterThanOrEqual(1);
    expect(judge(enforceJoint(P, 4, 'mirrored')).k).toBeGreaterThanOrEqual(1);
  });
  it('collinear keeps the partner distance and gives G1 but not C1', () => {
    const q = enforceJoint(P, 2, 'collinear');
    expect(Math.abs(dist(q[4]!, q[3]!) - dist(P[4]!, P[3]!))).toBeLessThan(IDENTITY);
    const c = judge(q);
    expect(c.g1).toBe(true);
    expect(c.k).toBe(0);
  });
  it('moving the joint carries both neighbours, in every mode; without previous nothing moves', () => {
    const moved = replace(P, 3, [0.2, 0.1]);
    const q = enforceJoint(moved, 3, 'free', P[3]);
    expect(Math.abs(q[2]![0]! - (P[2]![0]! + 0.2))).toBeLessThan(IDENTITY);
    expect(Math.abs(q[4]![1]! - (P[4]![1]! + 0.1))).toBeLessThan(IDENTITY);
    expect(enforceJoint(moved, 3, 'mirrored')).toEqual(moved);
  });
  it('a handle dragged onto the joint changes nothing and makes no NaN', () => {
    const onJoint = replace(P, 2, [0, 0]);
    const q = enforceJoint(onJoint, 2, 'mirrored');
    expect(q.flat().every(Number.isFinite)).toBe(true);
    expect(q[4]).toEqual(P[4]);
  });
  it('applies at every interior joint of a longer spline, never at the ends', () => {
    const ten = [...P, [2.2, 0.9], [2.6, 0.2], [3, 0]];
    const q = enforceJoint(ten, 5, 'mirrored'); // p6 of joint p7 (index 6): partner index 7
    expect(continuityAt(bezierSpline(q), 2 / 3).k).toBeGreaterThanOrEqual(1);
    expect(q.filter((_, i) => i !== 7)).toEqual(ten.filter((_, i) => i !== 7));
    expect(enforceJoint(ten, 1, 'mirrored')).toEqual(ten); // p2 belongs to the end point p1
    expect(enforceJoint(ten, 0, 'mirrored', [5, 5])).toEqual(ten);
  });
  it('rejects bad input, naming function, argument and rule', () => {
    expect(() => enforceJoint(P.slice(0, 6), 2, 'free')).toThrow('enforceJoint: needs 3n + 1 points, got 6');
    expect(() => enforceJoint(P, 7, 'free')).toThrow('enforceJoint: moved must be an index below 7, got 7');
    expect(() => enforceJoint(P, 2, 'c2' as never)).toThrow(
      "enforceJoint: mode must be 'free', 'collinear' or 'mirrored', got c2",
    );
    expect(() => c1Partner([0, 0], [1])).toThrow('c1Partner: p4 has dimension 1, expected 2');
  });
});
