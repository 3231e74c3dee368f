import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  BEZIER,
  BEZIER_TO_HERMITE,
  HERMITE,
  catmullRom,
  catmullRomToHermite,
  matrix4,
  multiply4,
  productTerms,
} from '../../src/math';
import { IDENTITY } from './tolerances';

describe('productTerms', () => {
  it('sums, in order, to the entry of the product, bit for bit', () => {
    const m = fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 16, maxLength: 16 });
    fc.assert(
      fc.property(m, m, fc.integer({ min: 0, max: 3 }), fc.integer({ min: 0, max: 3 }), (x, y, r, c) => {
        const a = matrix4([0, 1, 2, 3].map((i) => x.slice(4 * i, 4 * i + 4)));
        const b = matrix4([0, 1, 2, 3].map((i) => y.slice(4 * i, 4 * i + 4)));
        const t = productTerms(a, b, r, c);
        return t[0] + t[1] + t[2] + t[3] === multiply4(a, b)[r]![c];
      }),
      { seed: 16, numRuns: 200 },
    );
  });
  it("builds the lecture's matrices: Hermite × T(s) = Catmull-Rom, top-left −s; Hermite × C = Bézier", () => {
    for (const s of [0, 0.5, 1]) {
      const t = productTerms(HERMITE, catmullRomToHermite(s), 0, 0);
      expect(t).toEqual([2 * 0, -2 * 0, 1 * -s, 1 * 0]);
      for (let r = 0; r < 4; r++)
        for (let c = 0; c < 4; c++) {
          const sum = productTerms(HERMITE, catmullRomToHermite(s), r, c).reduce((a, b) => a + b, 0);
          expect(Math.abs(sum - catmullRom(s)[r]![c]!)).toBeLessThan(IDENTITY);
          const bz = productTerms(HERMITE, BEZIER_TO_HERMITE, r, c).reduce((a, b) => a + b, 0);
          expect(Math.abs(bz - BEZIER[r]![c]!)).toBeLessThan(IDENTITY);
        }
    }
    expect(() => productTerms(HERMITE, HERMITE, 4, 0)).toThrow(RangeError);
  });
});
