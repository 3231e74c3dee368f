import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  BEZIER,
  BEZIER_TO_HERMITE,
  HERMITE,
  blend,
  catmullRom,
  catmullRomToHermite,
  evalCubic,
  evalCubicDerivative,
  lerp,
  matrix4,
  multiply4,
  powerBasis,
  type Matrix4,
} from '../../../src/math';
import { CENTRAL_DIFFERENCE, IDENTITY } from '../tolerances';

/** Largest absolute entry-wise difference of two 4x4 matrices. */
function maxAbsDiff4(a: Matrix4, b: Matrix4): number {
  let m = 0;
  for (let i = 0; i < 4; i++) for (let j = 0; j < 4; j++) m = Math.max(m, Math.abs(a[i]![j]! - b[i]![j]!));
  return m;
}

const printedBezier = matrix4([
  [-1, 3, -3, 1],
  [3, -6, 3, 0],
  [-3, 3, 0, 0],
  [1, 0, 0, 0],
]);
const printedCatmullRom = (s: number) =>
  matrix4([
    [-s, 2 - s, s - 2, s],
    [2 * s, s - 3, 3 - 2 * s, -s],
    [-s, 0, s, 0],
    [0, 1, 0, 0],
  ]);
const P = [
  [0, 0, 1],
  [1, 2, -1],
  [3, 1, 0.5],
  [4, -2, 2],
];

describe('basis matrices', () => {
  it('BEZIER = HERMITE × BEZIER_TO_HERMITE equals the printed matrix', () => {
    expect(maxAbsDiff4(BEZIER, printedBezier)).toBeLessThan(IDENTITY);
    expect(maxAbsDiff4(multiply4(HERMITE, BEZIER_TO_HERMITE), BEZIER)).toBe(0);
  });
  it('catmullRom(s) equals the lecture matrix entry by entry', () => {
    for (const s of [0, 0.25, 0.5, 0.7, 1, -0.3, 2]) {
      expect(maxAbsDiff4(catmullRom(s), printedCatmullRom(s))).toBeLessThan(IDENTITY);
      expect(maxAbsDiff4(multiply4(HERMITE, catmullRomToHermite(s)), catmullRom(s))).toBe(0);
    }
    expect(maxAbsDiff4(catmullRom(), printedCatmullRom(0.5))).toBeLessThan(IDENTITY);
  });
  it('blending weights sum to 1 for Hermite positions, Bézier and Catmull-Rom', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0, max: 1, noNaN: true }),
        fc.double({ min: -2, max: 2, noNaN: true }),
        (u, s) => {
          const h = blend(HERMITE, u);
          expect(Math.abs(h[0] + h[1] - 1)).toBeLessThan(IDENTITY);
          const b = blend(BEZIER, u);
          expect(Math.abs(b.reduce((x, y) => x + y) - 1)).toBeLessThan(IDENTITY);
          const c = blend(catmullRom(s), u);
          expect(Math.abs(c.reduce((x, y) => x + y) - 1)).toBeLessThan(IDENTITY);
        },
      ),
      { seed: 42, numRuns: 200 },
    );
  });
  it('Hermite blending functions read off the matrix', () => {
    const u = 0.3;
    const w = blend(HERMITE, u);
    const expected = [
      2 * u ** 3 - 3 * u ** 2 + 1,
      -2 * u ** 3 + 3 * u ** 2,
      u ** 3 - 2 * u ** 2 + u,
      u ** 3 - u ** 2,
    ];
    w.forEach((x, i) => expect(Math.abs(x - expected[i]!)).toBeLessThan(IDENTITY));
    expect(powerBasis(2)).toEqual([8, 4, 2, 1]);
  });
  it('a Bézier segment is the Hermite segment with P′(0) = 3(p2 − p1), P′(1) = 3(p4 − p3)', () => {
    const [p1, p2, p3, p4] = P as [number[], number[], number[], number[]];
    const t0 = p2.map((x, d) => 3 * (x - p1[d]!));
    const t1 = p4.map((x, d) => 3 * (x - p3[d]!));
    for (let u = 0; u <= 1; u += 0.125) {
      const b = evalCubic(BEZIER, P, u);
      const h = evalCubic(HERMITE, [p1, p4, t0, t1], u);
      b.forEach((x, d) => expect(Math.abs(x - h[d]!)).toBeLessThan(IDENTITY));
    }
  });
  it('derivatives of Uᵀ M G match the Hermite end tangents and a central difference', () => {
    const G = [
      [0, 0],
      [1, 0],
      [2, 3],
      [-1, 1],
    ];
    expect(evalCubicDerivative(HERMITE, G, 0, 1)).toEqual([2, 3]);
    expect(evalCubicDerivative(HERMITE, G, 1, 1)).toEqual([-1, 1]);
    const h = 1e-5;
    const u = 0.37;
    const d2 = evalCubicDerivative(HERMITE, G, u, 2);
    const fd = evalCubicDerivative(HERMITE, G, u + h, 1).map(
      (x, d) => (x - evalCubicDerivative(HERMITE, G, u - h, 1)[d]!) / (2 * h),
    );
    d2.forEach((x, d) => expect(Math.abs(x - fd[d]!)).toBeLessThan(CENTRAL_DIFFERENCE));
  });
  it('lerp is exact at the ends', () => {
    const a = [0.1, -0];
    const b = [0.7, 3];
    expect(lerp(a, b, 0)).toEqual(a);
    expect(Object.is(lerp(a, b, 0)[1], -0)).toBe(true);
    expect(lerp(a, b, 1)).toEqual(b);
    expect(Math.abs(lerp(a, b, 0.5)[0]! - 0.4)).toBeLessThan(IDENTITY);
  });
  it('rejects bad input naming the function', () => {
    expect(() => lerp([1], [1, 2], 0.5)).toThrow('lerp: p1 and p2 must have the same dimension');
    expect(() => evalCubic(HERMITE, [[1]], 0)).toThrow('evalCubic: G must have 4 points, got 1');
    expect(() => catmullRom(NaN)).toThrow('catmullRom: tension must be finite');
    expect(() => matrix4([[1]])).toThrow(RangeError);
  });
});
