import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  arcLength,
  arcLengthAt,
  arcLengthTable,
  bezierSpline,
  catmullRomSpline,
  linearSpline,
  lookupSteps,
  preciseArcLengthTable,
  uAtArcLength,
} from '../../../src/math';
import { IDENTITY, PLAIN_ARC_LENGTH, PRECISE_ARC_LENGTH as PRECISE, TABLE_ROUND_TRIP } from '../tolerances';

/** Most calls of a plain function one arcLength may make (the promise of arcLength's doc comment). */
const PLAIN_CALLS = 20000;

/** Wraps f so that its calls are counted. */
function counted(f: (u: number) => number[]): { f: (u: number) => number[]; calls: () => number } {
  let n = 0;
  return { f: (u) => (n++, f(u)), calls: () => n };
}

describe('arc length', () => {
  it('the Bézier (0,0),(0,1),(1,1),(1,0) has length exactly 2: its speed is 3(1 − 2u + 2u²)', () => {
    const b = bezierSpline([
      [0, 0],
      [0, 1],
      [1, 1],
      [1, 0],
    ]);
    // independent check: Simpson on the closed-form speed, 20000 intervals
    const speed = (u: number): number => Math.hypot(6 * u - 6 * u * u, 3 - 6 * u);
    let simpson = 0;
    const N = 20000;
    for (let i = 0; i < N; i++) {
      const a = i / N;
      const c = (i + 1) / N;
      simpson += ((c - a) / 6) * (speed(a) + 4 * speed((a + c) / 2) + speed(c));
    }
    expect(Math.abs(simpson - 2)).toBeLessThan(IDENTITY); // Simpson is exact on a quadratic speed
    expect(Math.abs(arcLength(b) - 2)).toBeLessThan(2 * PRECISE);
    expect(Math.abs(arcLength(b, 0, 0.5) - 1)).toBeLessThan(2 * PRECISE);
    expect(Math.abs(arcLength(b, 0.5, 0) + 1)).toBeLessThan(2 * PRECISE);
  });
  it('a plain function works (finite differences): the unit circle quarter is π/2', () => {
    const quarter = (u: number) => [Math.cos((u * Math.PI) / 2), Math.sin((u * Math.PI) / 2)];
    expect(Math.abs(arcLength(quarter) - Math.PI / 2)).toBeLessThan(PLAIN_ARC_LENGTH * (Math.PI / 2));
    expect(Math.abs(arcLengthTable(quarter, 1).length - Math.SQRT2)).toBeLessThan(IDENTITY);
  });
  it('chord sums worked out by hand for a small table', () => {
    // polyline (0,0) -> (3,4) -> (3,10): samples at u = 0, 1/4, ..., 1
    const t = arcLengthTable(
      linearSpline([
        [0, 0],
        [3, 4],
        [3, 10],
      ]),
      4,
    );
    expect(Array.from(t.u)).toEqual([0, 0.25, 0.5, 0.75, 1]);
    expect(Array.from(t.s)).toEqual([0, 2.5, 5, 8, 11]);
    expect(t.length).toBe(11);
    expect(uAtArcLength(t, 6.5)).toBe(0.625);
    expect(uAtArcLength(t, 6.5, 'nearest')).toBe(0.5);
    expect(uAtArcLength(t, 7, 'nearest')).toBe(0.75);
    expect(uAtArcLength(t, -1)).toBe(0);
    expect(uAtArcLength(t, 99)).toBe(1);
    expect(arcLengthAt(t, 0.625)).toBe(6.5);
    expect(lookupSteps(t, 6.5)).toEqual([
      { lo: 0, hi: 4 },
      { lo: 2, hi: 4 },
      { lo: 2, hi: 3 },
    ]);
  });
  it('the table length error shrinks about 4× per doubling of N', () => {
    const c = catmullRomSpline([
      [0, 0, 0],
      [1, 2, 0.5],
      [3, 2.5, -1],
      [4, 0.5, 0],
      [6, 1, 2],
    ]);
    const L = arcLength(c);
    const errs = [16, 32, 64, 128, 256].map((n) => L - arcLengthTable(c, n).length);
    for (let i = 1; i < errs.length; i++) {
      const ratio = errs[i - 1]! / errs[i]!;
      expect(ratio).toBeGreaterThan(3.5);
      expect(ratio).toBeLessThan(4.5);
    }
  });
  it('zero-length curves are ordinary: finite u', () => {
    const t = arcLengthTable(
      linearSpline([
        [1, 1],
        [1, 1],
      ]),
      8,
    );
    expect(t.length).toBe(0);
    expect(uAtArcLength(t, 0.5)).toBe(0);
    expect(
      arcLength(
        linearSpline([
          [1, 1],
          [1, 1],
        ]),
      ),
    ).toBe(0);
  });
  it('property: arcLengthAt(uAtArcLength(s)) ≈ s, every mode finite, over random curves with coincident points', () => {
    const coord = fc.oneof(fc.constant(0), fc.constant(1), fc.double({ min: -100, max: 100, noNaN: true }));
    const point = fc.array(coord, { minLength: 3, maxLength: 3 });
    fc.assert(
      fc.property(
        fc.array(point, { minLength: 2, maxLength: 6 }),
        fc.double({ min: -0.2, max: 1.2, noNaN: true }),
        (p, x) => {
          const c = catmullRomSpline(p);
          const t = arcLengthTable(c, 64);
          const s = x * t.length;
          const sc = Math.min(Math.max(s, 0), t.length);
          const u = uAtArcLength(t, s);
          expect(Number.isFinite(u)).toBe(true);
          expect(Math.abs(arcLengthAt(t, u) - sc)).toBeLessThanOrEqual(
            TABLE_ROUND_TRIP * Math.max(1, t.length),
          );
          const pt = preciseArcLengthTable(c, 64);
          for (const mode of ['nearest', 'linear', 'cubic'] as const) {
            const v = uAtArcLength(pt, x * pt.length, mode);
            expect(v >= 0 && v <= 1).toBe(true);
          }
        },
      ),
      { seed: 42, numRuns: 200 },
    );
  });
  it('rejects bad input', () => {
    const c = linearSpline([[0], [1]]);
    expect(() => arcLengthTable(c, 0)).toThrow('arcLengthTable: samples must be an integer >= 1, got 0');
    expect(() => uAtArcLength(arcLengthTable(c, 2), NaN)).toThrow('uAtArcLength: s must be finite');
    expect(() => arcLength(c, 0, Infinity)).toThrow('arcLength: u1 must be finite');
    expect(() => arcLength({} as never)).toThrow('arcLength: curve must be a Curve or a function of u');
  });
});

describe('arc length of plain functions (finite-difference derivative)', () => {
  const controls = [
    [0, 0],
    [0, 1],
    [1, 1],
    [1, 0],
  ];
  const bezier = bezierSpline(controls);
  const rel = (x: number, ref: number): number => Math.abs(x - ref) / Math.abs(ref);

  it('the Bézier as u => bezierSpline(pts).at(u) finishes in bounded calls, to 1e-10 of the Curve', () => {
    // the regression: 7.9 million calls (31 s) when the tolerance sat below the finite-difference noise
    const c = counted((u) => bezierSpline(controls).at(u));
    const L = arcLength(c.f);
    expect(c.calls()).toBeLessThanOrEqual(PLAIN_CALLS);
    expect(rel(L, arcLength(bezier))).toBeLessThanOrEqual(PLAIN_ARC_LENGTH);
    const part = counted((u) => bezier.at(u));
    expect(rel(arcLength(part.f, 0.2, 0.7), arcLength(bezier, 0.2, 0.7))).toBeLessThanOrEqual(
      PLAIN_ARC_LENGTH,
    );
    expect(part.calls()).toBeLessThanOrEqual(PLAIN_CALLS);
  });
  it('a circle arc of radius 3 through 2 radians (not a polynomial) has length 6', () => {
    const c = counted((u) => [3 * Math.cos(2 * u), 3 * Math.sin(2 * u)]);
    expect(rel(arcLength(c.f), 6)).toBeLessThanOrEqual(PLAIN_ARC_LENGTH);
    expect(c.calls()).toBeLessThanOrEqual(PLAIN_CALLS);
  });
  it('far from the origin the noise floor grows with the coordinates, and the calls stay bounded', () => {
    const far = bezierSpline(controls.map(([x, y]) => [x! + 1000, y! + 1000]));
    const c = counted((u) => far.at(u));
    // rounding of coordinates near 1000 is 1000 times larger than near 1: so is the error allowed
    expect(rel(arcLength(c.f), 2)).toBeLessThanOrEqual(1000 * PLAIN_ARC_LENGTH);
    expect(c.calls()).toBeLessThanOrEqual(PLAIN_CALLS);
  });
  it('kinked and constant plain functions stay within the budget and finite', () => {
    const wave = counted((u) => [u, Math.abs(Math.sin(50 * u))]); // 16 kinks
    expect(Number.isFinite(arcLength(wave.f))).toBe(true);
    expect(wave.calls()).toBeLessThanOrEqual(PLAIN_CALLS);
    const still = counted(() => [2, 2]);
    expect(arcLength(still.f)).toBe(0);
    expect(still.calls()).toBeLessThanOrEqual(PLAIN_CALLS);
  });
  it('tables and their inverse behave on plain functions as on the Curve', () => {
    const f = (u: number): number[] => bezier.at(u);
    // chord tables only evaluate points: the same rows, bit for bit
    const chords = arcLengthTable(f, 50);
    expect(Array.from(chords.s)).toEqual(Array.from(arcLengthTable(bezier, 50).s));
    const pt = preciseArcLengthTable(f, 64);
    const ref = preciseArcLengthTable(bezier, 64);
    expect(rel(pt.length, arcLength(bezier))).toBeLessThanOrEqual(PLAIN_ARC_LENGTH);
    for (let i = 1; i < pt.s.length; i++) expect(pt.s[i]!).toBeGreaterThan(pt.s[i - 1]!);
    // the curve is symmetric about u = 1/2, where half its length (1) is reached
    for (const mode of ['linear', 'cubic'] as const) {
      expect(Math.abs(uAtArcLength(pt, 1, mode) - uAtArcLength(ref, 1, mode))).toBeLessThan(PLAIN_ARC_LENGTH);
    }
    expect(Math.abs(uAtArcLength(pt, 1, 'cubic') - 0.5)).toBeLessThan(PLAIN_ARC_LENGTH);
    expect(uAtArcLength(pt, pt.length)).toBe(1);
  });
});
