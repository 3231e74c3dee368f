import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { bezierHodograph, bezierSpline, deCasteljau } from '../../../src/math';
import { IDENTITY } from '../tolerances';

const P = [
  [-1.5, -0.7],
  [-0.9, 0.8],
  [0.7, 0.9],
  [1.5, -0.5],
];
const gap = (a: readonly number[], b: readonly number[]): number =>
  Math.max(...a.map((x, d) => Math.abs(x - b[d]!)));

describe('bezierHodograph', () => {
  it('of one cubic is the quadratic with controls 3(p2 − p1), 3(p3 − p2), 3(p4 − p3)', () => {
    const h = bezierHodograph(P);
    expect(h.controls).toEqual([0, 1, 2].map((k) => P[k + 1]!.map((x, d) => 3 * (x - P[k]![d]!))));
    expect([h.degree, h.segments, h.dimension]).toEqual([2, 1, 2]);
    // the ends are the controls, bit for bit
    expect(h.at(0)).toEqual(h.controls[0]);
    expect(h.at(1)).toEqual(h.controls[2]);
  });
  it('is P′ (and its derivative P″) of bezierSpline, and n(b1 − b0) of the last de Casteljau level but one', () => {
    const spline = bezierSpline(P);
    const h = bezierHodograph(P);
    for (let i = 0; i <= 20; i++) {
      const u = i / 20;
      expect(gap(h.at(u), spline.derivative(u))).toBeLessThan(IDENTITY);
      expect(gap(h.derivative(u), spline.derivative(u, 2))).toBeLessThan(IDENTITY);
      const [b0, b1] = deCasteljau(P, u)[2]!;
      expect(
        gap(
          h.at(u),
          b1!.map((x, d) => 3 * (x - b0![d]!)),
        ),
      ).toBeLessThan(IDENTITY);
    }
  });
  it('property: on random composite splines it matches the one-sided derivatives, jumps included', () => {
    const coord = fc.double({ min: -10, max: 10, noNaN: true });
    const point = fc.array(coord, { minLength: 3, maxLength: 3 });
    const spline = fc
      .integer({ min: 1, max: 4 })
      .chain((n) => fc.array(point, { minLength: 3 * n + 1, maxLength: 3 * n + 1 }));
    fc.assert(
      fc.property(spline, fc.double({ min: 0, max: 1, noNaN: true }), (controls, u) => {
        const s = bezierSpline(controls);
        const h = bezierHodograph(controls);
        const scale = Math.max(1, ...controls.flat().map(Math.abs)) * s.segments;
        expect(gap(h.at(u), s.derivative(u))).toBeLessThan(IDENTITY * scale);
        for (const side of ['left', 'right'] as const) {
          for (let i = 0; i <= s.segments; i++) {
            const knot = i / s.segments;
            expect(gap(h.derivativeSided(knot, 0, side), s.derivativeSided(knot, 1, side))).toBeLessThan(
              IDENTITY * scale,
            );
          }
        }
      }),
      { seed: 20261214, numRuns: 200 },
    );
  });
  it('rejects control counts other than 3n + 1', () => {
    expect(() => bezierHodograph([...P, [2, 2]])).toThrow('bezierHodograph: needs 3n + 1 controls, got 5');
    expect(() => bezierHodograph(P.slice(0, 3))).toThrow('bezierHodograph: needs at least 4 controls, got 3');
  });
});
