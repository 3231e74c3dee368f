import { describe, expect, it } from 'vitest';
import { bezierSpline, heading, linearSpline } from '../../../src/math';
import { circle } from '../analytic';
import { EVALUATION_ROUNDING, IDENTITY } from '../tolerances';

/** Angle difference wrapped into (−π, π]. */
const turn = (a: number, b: number): number => Math.atan2(Math.sin(a - b), Math.cos(a - b));
/**
 * Length in u of the reference chord at a cusp. P(ε) − P(0) = ε²/2 P″ + ε³/6 P‴ + …, so its direction
 * is off the limit by about (ε/3)|P‴|/|P″| radians, plus rounding of a chord only ε²|P″|/2 long.
 */
const CHORD = 1e-4;
const chordBound = (second: number, third: number): number =>
  (CHORD * third) / second + (4 * EVALUATION_ROUNDING) / ((CHORD * CHORD * second) / 2);

describe('heading', () => {
  it('on a circle is the tangent direction, 90° ahead of the radius (clockwise: 90° behind)', () => {
    const ccw = circle([1, -2], 2, 0.3);
    const cw = circle([1, -2], -2, 0.3);
    for (let i = 0; i <= 16; i++) {
      const u = i / 16;
      expect(Math.abs(turn(heading(ccw, u), 0.3 + 2 * Math.PI * u + Math.PI / 2))).toBeLessThan(IDENTITY);
      expect(Math.abs(turn(heading(cw, u), 0.3 - 2 * Math.PI * u - Math.PI / 2))).toBeLessThan(IDENTITY);
    }
  });
  it('on a line is constant, the ends included, and 3-D curves use x and y', () => {
    const line = linearSpline([
      [0, 0],
      [3, 4],
      [6, 8],
    ]);
    for (const u of [0, 0.25, 0.5, 1, -1, 2]) expect(heading(line, u)).toBe(Math.atan2(4, 3));
    expect(
      heading(
        linearSpline([
          [0, 0, 0],
          [0, -1, 5],
        ]),
        0.5,
      ),
    ).toBe(-Math.PI / 2);
  });
  it('at a cusp (P′ = 0) follows the chord the curve leaves along, from P″', () => {
    const start = bezierSpline([
      [0, 0],
      [0, 0],
      [1, 1],
      [2, 0],
    ]); // p1 = p2: P′(0) = 0
    const c = start.at(CHORD);
    expect(start.derivative(0)).toEqual([0, 0]);
    // P″(0) = 6(p3 − p1) = (6, 6), P‴ = 6(p4 − 3p3 + 3p2 − p1) = (−6, −18)
    expect(Math.abs(turn(heading(start, 0), Math.atan2(c[1]!, c[0]!)))).toBeLessThan(
      chordBound(Math.hypot(6, 6), Math.hypot(6, 18)),
    );
    expect(Math.abs(turn(heading(start, 0), Math.PI / 4))).toBeLessThan(IDENTITY);
    const end = bezierSpline([
      [0, 0],
      [1, 1],
      [2, 0],
      [2, 0],
    ]); // p3 = p4: P′(1) = 0, arriving along p2 → p4
    const a = end.at(1 - CHORD);
    // P″(1) = 6(p2 − 2p3 + p4) = (−6, 6), P‴ = 6(p4 − 3p3 + 3p2 − p1) = (−6, 18)
    expect(Math.abs(turn(heading(end, 1), Math.atan2(0 - a[1]!, 2 - a[0]!)))).toBeLessThan(
      chordBound(Math.hypot(6, 6), Math.hypot(6, 18)),
    );
    expect(Math.abs(turn(heading(end, 1), -Math.PI / 4))).toBeLessThan(IDENTITY);
  });
  it('a curve standing still returns the fallback (0 unless given), never NaN', () => {
    const still = linearSpline([
      [1, 1],
      [1, 1],
    ]);
    expect(heading(still, 0.5)).toBe(0);
    expect(heading(still, 0.5, 2.5)).toBe(2.5);
    expect(
      heading(
        bezierSpline([
          [0, 0],
          [1, 0],
          [2, 0],
          [3, 0],
        ]),
        NaN,
      ),
    ).toBe(0);
  });
  it('needs at least two coordinates', () => {
    expect(() => heading(linearSpline([[0], [1]]), 0.5)).toThrow(
      'heading: curve must have dimension >= 2, got 1',
    );
  });
});
