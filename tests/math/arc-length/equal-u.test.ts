import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  bezierSpline,
  catmullRomSpline,
  equalUCount,
  equalUGaps,
  equalUTicksInto,
  linearSpline,
} from '../../../src/math';
import { circle } from '../analytic';
import { IDENTITY } from '../tolerances';

const ticks = (curve: Parameters<typeof equalUTicksInto>[0], per: number): Float64Array => {
  const out = new Float64Array(2 * equalUCount(curve, per) * 3);
  equalUTicksInto(curve, per, out);
  return out;
};

describe('equalUTicksInto', () => {
  it('puts tick k at P(k/n), n = perSegment × segments, knots included, ends exact', () => {
    const pts = [
      [-1, 0],
      [0, 1],
      [1, -1],
      [2, 0.5],
    ];
    const c = catmullRomSpline(pts);
    expect(equalUCount(c, 4)).toBe(13);
    const out = ticks(c, 4);
    for (let k = 0; k <= 12; k++) {
      const p = c.at(k / 12);
      expect(out[6 * k]).toBe(p[0]);
      expect(out[6 * k + 1]).toBe(p[1]);
      expect(out[6 * k + 2]).toBe(0);
    }
    for (const k of [0, 4, 8, 12]) expect([out[6 * k], out[6 * k + 1]]).toEqual(pts[k / 4]);
  });
  it('points the second point along the unit tangent: on a circle, perpendicular to the radius', () => {
    const out = ticks(circle([1, 2], 0.5), 8);
    for (let k = 0; k <= 8; k++) {
      const [x, y, tx, ty] = [
        out[6 * k]!,
        out[6 * k + 1]!,
        out[6 * k + 3]! - out[6 * k]!,
        out[6 * k + 4]! - out[6 * k + 1]!,
      ];
      expect(Math.abs(Math.hypot(tx, ty) - 1)).toBeLessThan(IDENTITY);
      expect(Math.abs(tx * (x - 1) + ty * (y - 2))).toBeLessThan(IDENTITY);
    }
  });
  it('where the curve stops (Catmull-Rom, s = 0) it still has a direction: along P″, here the chord', () => {
    const c = catmullRomSpline(
      [
        [0, 0],
        [3, 4],
        [6, 0],
      ],
      { tension: 0 },
    );
    const out = ticks(c, 5);
    for (const k of [0, 5, 10]) {
      const t = [out[6 * k + 3]! - out[6 * k]!, out[6 * k + 4]! - out[6 * k + 1]!];
      const chord = k < 10 ? [3, k === 0 ? 4 : -4] : [3, -4];
      expect(Math.abs(Math.abs(t[0]! * chord[0]! + t[1]! * chord[1]!) - 5)).toBeLessThan(IDENTITY);
    }
    const still = ticks(
      linearSpline([
        [1, 1],
        [1, 1],
      ]),
      2,
    );
    expect([still[3]! - still[0]!, still[4]! - still[1]!]).toEqual([1, 0]);
  });
  it('rejects a buffer too small and a perSegment below 1', () => {
    const c = linearSpline([
      [0, 0],
      [1, 0],
    ]);
    expect(() => equalUTicksInto(c, 2, new Float64Array(17))).toThrow(/out needs at least 18/);
    expect(() => equalUTicksInto(c, 0, new Float64Array(99))).toThrow(RangeError);
  });
});

describe('equalUGaps', () => {
  it('is constant on a line traversed at constant speed', () => {
    for (const g of equalUGaps(
      linearSpline([
        [0, 0],
        [3, 4],
      ]),
      10,
    ))
      expect(Math.abs(g - 0.5)).toBeLessThan(IDENTITY);
  });
  it('bunches at the points of a Catmull-Rom spline with s = 0: the first gap is (3/m² − 2/m³)·|chord|', () => {
    // with s = 0 a segment is p_i + (3u² − 2u³)(p_{i+1} − p_i): the smoothstep, speed 0 at both ends
    fc.assert(
      fc.property(fc.integer({ min: 2, max: 20 }), fc.double({ min: 0.5, max: 5, noNaN: true }), (m, L) => {
        const gaps = equalUGaps(
          catmullRomSpline(
            [
              [0, 0],
              [L, 0],
              [L, L],
            ],
            { tension: 0 },
          ),
          m,
        );
        const first = (3 / m ** 2 - 2 / m ** 3) * L;
        return (
          Math.abs(gaps[0]! - first) < IDENTITY * L &&
          Math.abs(gaps[m - 1]! - first) < IDENTITY * L &&
          Math.abs(gaps[m]! - first) < IDENTITY * L
        );
      }),
      { seed: 16, numRuns: 50 },
    );
  });
  it('on a Bézier with p2 = p1 and p3 = p4 the gaps are those of the smoothstep: slow, fast, fast, slow', () => {
    // P = p1 + (3u² − 2u³)(p4 − p1): at u = 1/4, 1/2 it has gone 5/32 and 1/2 of the way
    const gaps = equalUGaps(
      bezierSpline([
        [0, 0],
        [0, 0],
        [2, 0],
        [2, 0],
      ]),
      4,
    );
    [2 * (5 / 32), 2 * (1 / 2 - 5 / 32), 2 * (1 / 2 - 5 / 32), 2 * (5 / 32)].forEach((g, k) =>
      expect(Math.abs(gaps[k]! - g)).toBeLessThan(IDENTITY),
    );
  });
});
