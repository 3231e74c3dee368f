import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  clampToRanges,
  clampToRangesInto,
  rangeToUnit,
  unitToRange,
  unitToRangeInto,
} from '../../../src/math';
import { IDENTITY } from '../tolerances';

/** The keyframing rig's avar ranges (root x, root y, three angles in degrees). */
const RANGES = [
  { min: -1, max: 1 },
  { min: -0.6, max: 0.6 },
  { min: -180, max: 180 },
  { min: -150, max: 150 },
  { min: -120, max: 120 },
];

describe('avar ranges', () => {
  it('clamps into the ranges; missing values count as 0, non-finite ones go to the middle', () => {
    expect(clampToRanges([5, -5, 200, NaN, Infinity], RANGES)).toEqual([1, -0.6, 180, 0, 0]);
    expect(clampToRanges([0.5], RANGES)).toEqual([0.5, 0, 0, 0, 0]);
    expect(clampToRanges([NaN], [{ min: 2, max: 4 }])).toEqual([3]);
  });
  it('maps the ends of every range to −1 and 1 exactly, and back', () => {
    expect(
      rangeToUnit(
        RANGES.map((r) => r.min),
        RANGES,
      ),
    ).toEqual([-1, -1, -1, -1, -1]);
    expect(
      rangeToUnit(
        RANGES.map((r) => r.max),
        RANGES,
      ),
    ).toEqual([1, 1, 1, 1, 1]);
    expect(unitToRange([-1, -1, -1, -1, -1], RANGES)).toEqual(RANGES.map((r) => r.min));
    expect(unitToRange([1, 1, 1, 1, 1], RANGES)).toEqual(RANGES.map((r) => r.max));
    expect(rangeToUnit([0, 0, 0, 0, 0], RANGES)).toEqual([0, 0, 0, 0, 0]);
    expect(rangeToUnit([3], [{ min: 3, max: 3 }])).toEqual([0]); // zero width: finite
  });
  it('property: unitToRange inverts rangeToUnit, and the map is the affine one through the ends', () => {
    const pose = fc.tuple(...RANGES.map((r) => fc.double({ min: r.min, max: r.max, noNaN: true })));
    fc.assert(
      fc.property(pose, (p) => {
        const unit = rangeToUnit(p, RANGES);
        const back = unitToRange(unit, RANGES);
        p.forEach((x, i) => {
          const r = RANGES[i]!;
          // independent reference: the fraction of the way from min to max
          expect(Math.abs((unit[i]! + 1) / 2 - (x - r.min) / (r.max - r.min))).toBeLessThan(IDENTITY);
          expect(Math.abs(back[i]! - x)).toBeLessThan(IDENTITY * Math.max(1, Math.abs(r.max)));
        });
      }),
      { seed: 20261214, numRuns: 200 },
    );
  });
  it('clampToRangesInto clamps as clampToRanges does, into the buffer it is given', () => {
    const out = new Float64Array(5);
    expect(clampToRangesInto([5, -5, 200, NaN, Infinity], RANGES, out)).toBe(out);
    expect([...out]).toEqual(clampToRanges([5, -5, 200, NaN, Infinity], RANGES));
    expect(() => clampToRangesInto([0], RANGES, new Float64Array(4))).toThrow(
      'clampToRangesInto: out needs at least 5 numbers, got 4',
    );
    expect(() => clampToRangesInto([0], [{ min: 0, max: Infinity }], out)).toThrow(
      'clampToRangesInto: ranges[0].max must be finite, got Infinity',
    );
  });
  it('unitToRangeInto writes into the buffer it is given', () => {
    const out = new Float64Array(5);
    expect(unitToRangeInto([0, 0, 0.5, 0, 0], RANGES, out)).toBe(out);
    expect(out[2]).toBe(90);
  });
  it('rejects bad ranges and short buffers', () => {
    expect(() => rangeToUnit([0], [{ min: 1, max: 0 }])).toThrow(
      'rangeToUnit: ranges[0].min must be <= ranges[0].max, got ranges[0].min = 1 > ranges[0].max = 0',
    );
    expect(() => clampToRanges([0], [{ min: NaN, max: 0 }])).toThrow(
      'clampToRanges: ranges[0].min must be finite, got NaN',
    );
    expect(() => unitToRangeInto([0], RANGES, new Float64Array(2))).toThrow(
      'unitToRangeInto: out needs at least 5 numbers, got 2',
    );
  });
});
