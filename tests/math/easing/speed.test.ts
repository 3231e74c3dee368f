import { describe, expect, it } from 'vitest';
import {
  arcLength,
  catmullRomSpline,
  constantSpeed,
  linearSpline,
  moveAlong,
  sineEase,
} from '../../../src/math';
import { BENCH_POINTS, spacingErrors } from '../spacing';
import {
  IDENTITY,
  PRECISE_ARC_LENGTH,
  PRECISE_POSITION,
  PRECISE_SPACING,
  TABLE_SPACING,
} from '../tolerances';

describe('moveAlong', () => {
  const curve = catmullRomSpline(BENCH_POINTS);
  it('exposes every stage of t → s → u → P(u) and hits the ends exactly', () => {
    const m = moveAlong(curve, sineEase, { samples: 100 });
    expect(m(0)).toEqual(BENCH_POINTS[0]);
    expect(m(1)).toEqual(BENCH_POINTS[7]);
    const st = m.stages(0.5);
    expect(st.t).toBe(0.5);
    expect(Math.abs(st.s - m.length / 2)).toBeLessThan(IDENTITY * m.length);
    expect(st.point).toEqual(curve.at(st.u));
    // the allocation-free readings give the same numbers as the stages
    expect(m.sAt(0.5)).toBe(st.s);
    expect(m.uAt(0.5)).toBe(st.u);
    expect([...m.atInto(0.5, new Float64Array(curve.dimension))]).toEqual(st.point);
    expect(m.table.u.length).toBe(101);
    expect(m.length).toBe(m.table.length);
  });
  it("'precise' spaces 1000 points to better than 3e-4, 'table' is first order", () => {
    const us = (method: 'table' | 'precise') => {
      const m = moveAlong(curve, constantSpeed, { samples: 200, method });
      return Array.from({ length: 1001 }, (_, k) => m.uAt(k / 1000));
    };
    const table = spacingErrors(curve, us('table'));
    const precise = spacingErrors(curve, us('precise'));
    expect(table.spacing).toBeLessThan(TABLE_SPACING);
    expect(precise.spacing).toBeLessThan(PRECISE_SPACING);
    expect(precise.position).toBeLessThan(PRECISE_POSITION);
    expect(
      Math.abs(moveAlong(curve, constantSpeed, { method: 'precise' }).length - arcLength(curve)),
    ).toBeLessThan(PRECISE_ARC_LENGTH * arcLength(curve));
  });
  it('zero-length paths stay put, finite', () => {
    const m = moveAlong(
      linearSpline([
        [2, 2],
        [2, 2],
      ]),
      sineEase,
      { method: 'precise' },
    );
    expect(m(0.5)).toEqual([2, 2]);
  });
  it('rejects bad input', () => {
    expect(() => moveAlong(curve, constantSpeed, { samples: 0 })).toThrow(
      'moveAlong: options.samples must be an integer >= 1, got 0',
    );
    expect(() => moveAlong(curve, constantSpeed, { method: 'fast' as never })).toThrow(
      "moveAlong: options.method must be 'table' or 'precise'",
    );
  });
});
