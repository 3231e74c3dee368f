import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  arcLength,
  arcLengthInverse,
  arcLengthInverseSlope,
  arcLengthTable,
  catmullRomSpline,
  constantSpeed,
  largestPositionGap,
  motionSpeed,
  moveAlong,
  preciseArcLengthTable,
  sineEase,
  speedSamples,
} from '../../../src/math';
import { ARC_KEYS } from '../arc-keys';

const KEYS = ARC_KEYS;

describe('the table error felt: speed and position of s = t', () => {
  const curve = catmullRomSpline(KEYS);
  const L = arcLength(curve);
  const precise = moveAlong(curve, constantSpeed, { method: 'precise', samples: 200 });
  const worstSpeed = (n: number): number => {
    const m = moveAlong(curve, constantSpeed, { method: 'table', samples: n });
    const { v } = speedSamples(m, 3);
    return Math.max(...v.map((x) => Math.abs(x - m.length))) / L;
  };
  it('the precise inversion keeps |dP/dt| at L (relative 1e-3)', () => {
    for (let k = 1; k < 50; k++)
      expect(Math.abs(motionSpeed(precise, (k + 0.3) / 50) - precise.length)).toBeLessThan(1e-3 * L);
  });
  it('a linear table lookup misses the speed, less with more rows: N = 10 worse than 50 worse than 200', () => {
    const [a, b, c] = [worstSpeed(10), worstSpeed(50), worstSpeed(200)];
    expect(a).toBeGreaterThan(b);
    expect(b).toBeGreaterThan(c);
    expect(a).toBeGreaterThan(0.05); // felt: more than 5 % off somewhere with 10 rows
  });
  it('position error falls with N', () => {
    const e = [10, 50, 200].map((n) =>
      largestPositionGap(moveAlong(curve, constantSpeed, { method: 'table', samples: n }), precise),
    );
    expect(e[0]!).toBeGreaterThan(e[1]!);
    expect(e[1]!).toBeGreaterThan(e[2]!);
  });
});

describe('the speed is exact, not a difference quotient', () => {
  const curve = catmullRomSpline(KEYS);
  it('inside a row of a linear lookup, |dP/dt| = L_N · |P′(u)| · Δu/Δs: against a central difference well inside the row', () => {
    for (const n of [10, 200]) {
      const m = moveAlong(curve, constantSpeed, { method: 'table', samples: n });
      const { u, s } = m.table;
      for (const i of [0, Math.floor(n / 3), n - 1]) {
        // the middle of row i in time, and a step far smaller than the row (no boundary crossed)
        const t = (s[i]! + s[i + 1]!) / 2 / m.length;
        const h = ((s[i + 1]! - s[i]!) / m.length) * 1e-4;
        const p = m(t - h);
        const q = m(t + h);
        const fd = Math.hypot(q[0]! - p[0]!, q[1]! - p[1]!) / (2 * h);
        const d = curve.derivative(m.uAt(t));
        const exact = m.length * Math.hypot(d[0]!, d[1]!) * ((u[i + 1]! - u[i]!) / (s[i + 1]! - s[i]!));
        expect(Math.abs(motionSpeed(m, t) - exact)).toBeLessThan(1e-12 * exact);
        expect(Math.abs(fd - exact)).toBeLessThan(1e-6 * exact);
      }
    }
  });
  it('at a row boundary the two sides are the two rows: the jump is drawn, not smeared', () => {
    const m = moveAlong(curve, constantSpeed, { method: 'table', samples: 10 });
    const { u, s } = m.table;
    const t = s[3]! / m.length;
    const d = curve.derivative(u[3]!);
    const sp = m.length * Math.hypot(d[0]!, d[1]!);
    expect(motionSpeed(m, t, 'left')).toBeCloseTo((sp * (u[3]! - u[2]!)) / (s[3]! - s[2]!), 9);
    expect(motionSpeed(m, t, 'right')).toBeCloseTo((sp * (u[4]! - u[3]!)) / (s[4]! - s[3]!), 9);
  });
  it('an ease multiplies by its velocity: the sine ease at rest at t = 0 and t = 1, π/2·L-ish in the middle', () => {
    const m = moveAlong(curve, sineEase, { method: 'precise', samples: 200 });
    expect(motionSpeed(m, 0)).toBe(0);
    expect(Math.abs(motionSpeed(m, 1, 'left'))).toBeLessThan(1e-12);
    expect(Math.abs(motionSpeed(m, 0.5) - (Math.PI / 2) * m.length)).toBeLessThan(1e-3 * m.length);
  });
  it('the cubic lookup’s slope is the derivative of its u(s) (seeded, against a central difference)', () => {
    const table = preciseArcLengthTable(curve, 40);
    const inv = arcLengthInverse(table, 'cubic');
    const slope = arcLengthInverseSlope(table, 'cubic');
    fc.assert(
      fc.property(fc.double({ min: 0.01, max: 0.99, noNaN: true }), (f) => {
        const s = f * table.length;
        const h = 1e-6;
        const fd = (inv(s + h) - inv(s - h)) / (2 * h);
        expect(Math.abs(slope(s) - fd)).toBeLessThan(1e-5 * Math.max(1, Math.abs(fd)));
      }),
      { seed: 17, numRuns: 200 },
    );
    expect(arcLengthInverseSlope(table, 'nearest')(1)).toBe(0);
    const zero = arcLengthTable(
      catmullRomSpline([
        [1, 1],
        [1, 1],
      ]),
      4,
    );
    expect(arcLengthInverseSlope(zero)(0.5)).toBe(0);
  });
  it('speedSamples gives N·(inside + 2) points, ascending, starting at t = 0 and ending at t = 1', () => {
    const m = moveAlong(curve, constantSpeed, { method: 'table', samples: 50 });
    const { t, v } = speedSamples(m, 1);
    expect(t.length).toBe(150);
    expect(v.length).toBe(150);
    expect(t[0]).toBe(0);
    expect(t[149]).toBe(1);
    for (let i = 1; i < t.length; i++) expect(t[i]!).toBeGreaterThanOrEqual(t[i - 1]!);
    expect(v.every((x) => Number.isFinite(x) && x > 0)).toBe(true);
  });
});
