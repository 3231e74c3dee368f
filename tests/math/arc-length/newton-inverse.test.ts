import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  arcLength,
  arcLengthTable,
  catmullRomSpline,
  newtonArcLengthInverse,
  uAtArcLength,
} from '../../../src/math';
import { IDENTITY } from '../tolerances';
import { ARC_KEYS } from '../arc-keys';

const KEYS = ARC_KEYS;

/** An independent inverse: plain bisection on arclength(0, u) = s, 80 halvings (to below 1e-16). */
function bisect(curve: ReturnType<typeof catmullRomSpline>, s: number): number {
  let lo = 0;
  let hi = 1;
  for (let i = 0; i < 80; i++) {
    const mid = (lo + hi) / 2;
    if (arcLength(curve, 0, mid) < s) lo = mid;
    else hi = mid;
  }
  return (lo + hi) / 2;
}

describe('Newton–Raphson arc-length inversion (Parent)', () => {
  const curve = catmullRomSpline(KEYS);
  const L = arcLength(curve);
  it('converges to the precise inverse within 1e-12, in a few iterations, from the uniform guess', () => {
    for (const f of [0.05, 0.37, 0.5, 0.82, 0.99]) {
      const r = newtonArcLengthInverse(curve, f * L, { length: L });
      expect(Math.abs(r.u - bisect(curve, f * L))).toBeLessThan(IDENTITY);
      expect(Math.abs(arcLength(curve, 0, r.u) - f * L)).toBeLessThan(IDENTITY * L);
      expect(r.iterations).toBeGreaterThan(0);
      expect(r.iterations).toBeLessThanOrEqual(8);
      expect(r.steps.length).toBe(r.iterations);
      expect(Math.abs(r.steps[r.steps.length - 1]!.residual)).toBeLessThan(IDENTITY * L);
    }
  });
  it('from the linear table lookup it needs fewer steps than from the uniform guess', () => {
    const table = arcLengthTable(curve, 10);
    const s = 0.37 * L;
    const fromTable = newtonArcLengthInverse(curve, s, {
      length: L,
      start: uAtArcLength(table, s * (table.length / L), 'linear'),
    });
    const fromGuess = newtonArcLengthInverse(curve, s, { length: L });
    expect(fromTable.iterations).toBeLessThanOrEqual(fromGuess.iterations);
  });
  it('ends exact: s = 0 gives u = 0, s = L gives u = 1, with no step; s beyond is clamped', () => {
    expect(newtonArcLengthInverse(curve, 0).u).toBe(0);
    expect(newtonArcLengthInverse(curve, 0).iterations).toBe(0);
    expect(newtonArcLengthInverse(curve, L, { length: L }).u).toBe(1);
    expect(newtonArcLengthInverse(curve, 2 * L, { length: L }).u).toBe(1);
    expect(() => newtonArcLengthInverse(curve, NaN)).toThrow(RangeError);
  });
  it('a bad start (the far end) and a cusp still converge: bisection steps take over (seeded)', () => {
    // Two coincident keys give a zero speed at a joint.
    const cusp = catmullRomSpline([
      [0, 0],
      [1, 0],
      [1, 0],
      [2, 1],
    ]);
    const Lc = arcLength(cusp);
    fc.assert(
      fc.property(
        fc.double({ min: 0.01, max: 0.99, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (f, start) => {
          const r = newtonArcLengthInverse(cusp, f * Lc, { length: Lc, start });
          expect(Math.abs(arcLength(cusp, 0, r.u) - f * Lc)).toBeLessThan(1e-11 * Lc);
        },
      ),
      { seed: 17, numRuns: 30 },
    );
    const far = newtonArcLengthInverse(curve, 0.1 * L, { length: L, start: 1 });
    expect(far.steps.some((st) => st.kind === 'bisection') || far.iterations < 10).toBe(true);
    expect(Math.abs(far.u - bisect(curve, 0.1 * L))).toBeLessThan(IDENTITY);
  });
});
