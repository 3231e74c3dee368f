import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { blend, catmullRom, catmullRomSpline, lagrangeCurve, pointWeights } from '../../../src/math';
import { IDENTITY } from '../tolerances';

const M = 7;
const lag = pointWeights(lagrangeCurve, M);
const cr = pointWeights((p) => catmullRomSpline(p), M);
const w = (c: (typeof lag)[number], u: number): number => c.at(u)[0]!;

/** Independent Lagrange basis: the product formula at knots j/(M − 1). */
const basis = (i: number, u: number): number => {
  let v = 1;
  for (let j = 0; j < M; j++) if (j !== i) v *= (u - j / (M - 1)) / ((i - j) / (M - 1));
  return v;
};

describe('pointWeights', () => {
  it('sum to 1 at every u (partition of unity), Lagrange and Catmull-Rom', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (u) => {
        expect(Math.abs(lag.reduce((s, c) => s + w(c, u), 0) - 1)).toBeLessThan(IDENTITY);
        expect(Math.abs(cr.reduce((s, c) => s + w(c, u), 0) - 1)).toBeLessThan(IDENTITY);
      }),
      { seed: 16, numRuns: 200 },
    );
  });

  it('are 1 at their own knot and 0 at the others (interpolation)', () => {
    for (let i = 0; i < M; i++)
      for (let j = 0; j < M; j++) {
        expect(w(lag[i]!, j / (M - 1))).toBeCloseTo(i === j ? 1 : 0, 12);
        expect(w(cr[i]!, j / (M - 1))).toBeCloseTo(i === j ? 1 : 0, 12);
      }
  });

  it("Lagrange's weight is the basis polynomial Lᵢ(u): it spans the whole curve", () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: M - 1 }), fc.double({ min: 0, max: 1, noNaN: true }), (i, u) => {
        expect(Math.abs(w(lag[i]!, u) - basis(i, u))).toBeLessThan(1e-11);
      }),
      { seed: 17, numRuns: 200 },
    );
    // p4's weight is non-zero inside every one of the six knot intervals
    for (let s = 0; s < M - 1; s++) expect(Math.abs(w(lag[3]!, (s + 0.5) / (M - 1)))).toBeGreaterThan(0.01);
  });

  it('a Catmull-Rom weight is exactly 0 outside the four segments around its point, and the blend inside', () => {
    const seg = M - 1;
    const B = catmullRom(0.5);
    for (let i = 0; i < M; i++) {
      for (let s = 0; s < seg; s++) {
        for (const f of [0.1, 0.5, 0.9]) {
          const u = (s + f) / seg;
          const v = w(cr[i]!, u);
          // segment s blends p(s−1), p(s), p(s+1), p(s+2): point i is in it when s − 1 ≤ i ≤ s + 2
          if (i < s - 1 || i > s + 2) expect(v).toBe(0);
          else if (i >= 1 && i <= M - 2 && s >= 1 && s <= seg - 2)
            expect(Math.abs(v - blend(B, f)[i - s + 1]!)).toBeLessThan(IDENTITY);
        }
      }
    }
  });

  it('rejects fewer than two points', () => {
    expect(() => pointWeights(lagrangeCurve, 1)).toThrow(/pointWeights: count/);
  });
});
