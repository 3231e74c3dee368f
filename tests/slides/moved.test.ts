import { describe, expect, it } from 'vitest';
import { catmullRomSpline, lagrangeCurve, linearSpline } from '../../src/math';
import { movedBetween, movedSamples, sampleAtU } from '../../src/slides/kit/moved';

const pts = [
  [-2, 0],
  [-1, 0.5],
  [0, -0.3],
  [1, 0.6],
  [2, 0],
  [3, 0.2],
  [4, -0.4],
];
const dragged = pts.map((p, i) => (i === 1 ? [p[0]!, p[1]! + 0.5] : p));

describe('movedBetween', () => {
  it('reports nothing moved for the same curve', () => {
    const m = movedBetween(catmullRomSpline(pts), catmullRomSpline(pts), 200, 1e-9);
    expect(m.fraction).toBe(0);
    expect(m.max).toBe(0);
  });
  it('moves the whole Lagrange curve but only nearby Catmull-Rom segments', () => {
    const lag = movedBetween(lagrangeCurve(pts), lagrangeCurve(dragged), 601, 1e-6);
    const cr = movedBetween(catmullRomSpline(pts), catmullRomSpline(dragged), 601, 1e-6);
    expect(lag.fraction).toBeGreaterThan(0.95);
    // Catmull-Rom: moving p2 changes the three segments touching it of six (plus rounding at the edges).
    expect(cr.fraction).toBeLessThan(0.5 + 0.01);
    expect(cr.mask[600]).toBe(0);
  });
});

describe('sampleAtU and movedSamples', () => {
  it('sample a line at exact points, into the buffer they are given', () => {
    const buf = new Float64Array(10);
    const out = sampleAtU(linearSpline([[0, 0], [4, 2]]), 5, buf);
    expect(out).toBe(buf);
    expect([...out]).toEqual([0, 0, 1, 0.5, 2, 1, 3, 1.5, 4, 2]);
  });
  it('measure a parallel shift exactly: every sample moved by 0.5', () => {
    const a = sampleAtU(linearSpline([[0, 0], [1, 0]]), 11);
    const b = sampleAtU(linearSpline([[0, 0.5], [1, 0.5]]), 11);
    const m = movedSamples(a, b, 2, 11, 0.4);
    expect(m.max).toBe(0.5);
    expect(m.fraction).toBe(1);
    expect(movedSamples(a, b, 2, 11, 0.5).fraction).toBe(0); // "more than" the threshold
  });
  it('refuse curves of different dimensions', () => {
    expect(() => movedBetween(linearSpline([[0, 0], [1, 0]]), linearSpline([[0, 0, 0], [1, 0, 0]]), 10, 0.1)).toThrow(/same dimension/);
  });
});
