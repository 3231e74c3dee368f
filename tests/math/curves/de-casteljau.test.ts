import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { bezierSpline, deCasteljau, deCasteljauInto, deCasteljauSize } from '../../../src/math';
import type { Point } from '../../../src/math';
import { IDENTITY } from '../tolerances';

const P = [
  [-1.5, -0.7],
  [-0.9, 0.8],
  [0.7, 0.9],
  [1.5, -0.5],
];

const binomial = (n: number, k: number): number => {
  let c = 1;
  for (let j = 1; j <= k; j++) c = (c * (n - k + j)) / j;
  return c;
};

/** Independent reference: point i of level k is the degree-k Bernstein form on controls i..i+k. */
function bernstein(controls: readonly Point[], u: number): number[] {
  const n = controls.length - 1;
  const out = controls[0]!.map(() => 0);
  controls.forEach((p, j) => {
    const w = binomial(n, j) * (1 - u) ** (n - j) * u ** j;
    p.forEach((x, d) => (out[d] = out[d]! + w * x));
  });
  return out;
}

const gap = (a: readonly number[], b: readonly number[]): number =>
  Math.max(...a.map((x, d) => Math.abs(x - b[d]!)));

describe('deCasteljau', () => {
  it('lands on the Bézier curve of src/math at every u, through levels of 3 and 2 points', () => {
    const curve = bezierSpline(P);
    for (let i = 0; i <= 20; i++) {
      const u = i / 20;
      const levels = deCasteljau(P, u);
      expect(levels.map((l) => l.length)).toEqual([4, 3, 2, 1]);
      expect(gap(levels[3]![0]!, curve.at(u))).toBeLessThan(IDENTITY);
    }
  });
  it('is exact at the ends: every level is a copy of the controls (signed zeros kept)', () => {
    const Q = [
      [-0, 1],
      [2, -0],
      [3, 4],
      [5, 6],
    ];
    const at0 = deCasteljau(Q, 0);
    const at1 = deCasteljau(Q, 1);
    at0.forEach((level, k) => expect(level).toEqual(Q.slice(0, 4 - k)));
    at1.forEach((level, k) => expect(level).toEqual(Q.slice(k)));
    expect(at0[3]![0]).toEqual(Q[0]);
    expect(at1[3]![0]).toEqual(Q[3]);
  });
  it('property: every point of every level equals the Bernstein form on its controls, any degree and dimension', () => {
    const coord = fc.double({ min: -100, max: 100, noNaN: true });
    const config = fc
      .integer({ min: 1, max: 4 })
      .chain((dim) =>
        fc.array(fc.array(coord, { minLength: dim, maxLength: dim }), { minLength: 1, maxLength: 9 }),
      );
    fc.assert(
      fc.property(config, fc.double({ min: 0, max: 1, noNaN: true }), (controls, u) => {
        const scale = Math.max(1, ...controls.flat().map(Math.abs));
        deCasteljau(controls, u).forEach((level, k) =>
          level.forEach((q, i) =>
            expect(gap(q, bernstein(controls.slice(i, i + k + 1), u))).toBeLessThan(IDENTITY * scale),
          ),
        );
      }),
      { seed: 20261214, numRuns: 300 },
    );
  });
  it('clamps u (NaN counts as 0) and takes a single control', () => {
    expect(deCasteljau(P, -2)).toEqual(deCasteljau(P, 0));
    expect(deCasteljau(P, 7)).toEqual(deCasteljau(P, 1));
    expect(deCasteljau(P, NaN)).toEqual(deCasteljau(P, 0));
    expect(deCasteljau([[1, 2, 3]], 0.4)).toEqual([[[1, 2, 3]]]);
  });
  it('deCasteljauInto writes the same triangle, level by level, into the given buffer', () => {
    const buf = new Float64Array(deCasteljauSize(4) * 2);
    expect(deCasteljauInto(P, 0.3, buf)).toBe(buf);
    expect(Array.from(buf)).toEqual(deCasteljau(P, 0.3).flat(2));
    expect(deCasteljauSize(4)).toBe(10);
  });
  it('rejects bad input, naming function, argument and rule', () => {
    expect(() => deCasteljau([], 0.5)).toThrow('deCasteljau: needs at least 1 controls, got 0');
    expect(() => deCasteljau([[0], [0, 1]], 0.5)).toThrow(
      'deCasteljau: controls[1] has dimension 2, expected 1',
    );
    expect(() => deCasteljauInto(P, 0.5, new Float64Array(19))).toThrow(
      'deCasteljauInto: out needs at least 20 numbers, got 19',
    );
  });
});
