import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  arcLength,
  catmullRomSpline,
  constantSpeed,
  exactArcLength,
  largestPositionGap,
  moveAlong,
  newtonArcLengthInverse,
  positionErrors,
} from '../../../src/math';
import { ARC_KEYS } from '../arc-keys';
import { IDENTITY, PRECISE_ARC_LENGTH, PRECISE_POSITION } from '../tolerances';

const curve = catmullRomSpline(ARC_KEYS);
const L = arcLength(curve);

describe('exactArcLength: arclength(0, u) from the nearest precise row', () => {
  it('agrees with the adaptive arcLength(curve, 0, u) to 1e-12 relative (seeded u), exact at the ends', () => {
    const exact = exactArcLength(curve);
    expect(Math.abs(exact.length - L)).toBeLessThan(PRECISE_ARC_LENGTH * L);
    expect(exact.to(0)).toBe(0);
    expect(exact.to(1)).toBe(exact.length);
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (u) => {
        expect(Math.abs(exact.to(u) - arcLength(curve, 0, u))).toBeLessThan(PRECISE_ARC_LENGTH * L);
      }),
      { seed: 17, numRuns: 200 },
    );
  });
  it('Newton–Raphson on it lands where Newton on the adaptive integral lands (within 1e-12)', () => {
    const exact = exactArcLength(curve);
    for (const f of [0.1, 0.37, 0.82]) {
      const a = newtonArcLengthInverse(curve, f * L, { length: L, arcLengthTo: exact.to }).u;
      const b = newtonArcLengthInverse(curve, f * L, { length: L }).u;
      expect(Math.abs(a - b)).toBeLessThan(IDENTITY);
    }
  });
});

describe('positionErrors: the table’s error in position, against N', () => {
  const ns = [4, 10, 50, 200];
  const r = positionErrors(curve, ns, 100);
  it('the linear lookup’s error is the distance to the precise motion’s points (same 101 times, independent inverse)', () => {
    const precise = moveAlong(curve, constantSpeed, { method: 'precise', samples: 400 });
    ns.forEach((n, i) => {
      const ref = largestPositionGap(
        moveAlong(curve, constantSpeed, { method: 'table', samples: n }),
        precise,
        100,
      );
      // the precise motion is itself off by up to PRECISE_POSITION·L
      expect(Math.abs(r.linear[i]! - ref)).toBeLessThan(2 * PRECISE_POSITION * L);
    });
  });
  it('falls with N, and one Newton step from the table’s answer gains orders of magnitude (quadratic convergence)', () => {
    for (let i = 1; i < ns.length; i++) expect(r.linear[i]!).toBeLessThan(r.linear[i - 1]!);
    // (not at the smallest N: from a poor start the one step may land farther, a bisection step)
    for (let i = 2; i < ns.length; i++) expect(r.newton[i]!).toBeLessThan(r.newton[i - 1]!);
    // at N = 10 the lecture's table is off by about 6 cm on a 4.76 m path; one step leaves under 1 cm
    expect(r.linear[1]!).toBeGreaterThan(0.05);
    expect(r.linear[1]!).toBeLessThan(0.07);
    expect(r.newton[1]!).toBeLessThan(0.01);
    // from N = 50 on, the Newton step's error is below the square of the linear error (relative to L), times 10
    for (let i = 2; i < ns.length; i++) expect(r.newton[i]!).toBeLessThan((10 * r.linear[i]! ** 2) / L);
  });
  it('a zero-length curve has error 0; bad input is a RangeError naming the argument', () => {
    const dot = catmullRomSpline([
      [0.3, 0.2],
      [0.3, 0.2],
    ]);
    const z = positionErrors(dot, [2, 10], 10);
    for (const e of [...z.linear, ...z.newton]) expect(e).toBeLessThan(1e-15);
    expect(() => positionErrors(curve, [0], 10)).toThrow(/ns\[0\]/);
    expect(() => positionErrors(curve, [10], 0)).toThrow(/times/);
  });
});
