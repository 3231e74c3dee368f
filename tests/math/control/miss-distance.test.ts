import { describe, expect, it } from 'vitest';
import { bezierSpline, catmullRomSpline, linearSpline, missDistance, sampleCurve } from '../../../src/math';
import type { Curve, Point } from '../../../src/math';
import { IDENTITY } from '../tolerances';

const pts = [
  [-2, -0.5],
  [-1.4, 0.7],
  [-0.7, 0.6],
  [0, -0.2],
  [0.7, -0.6],
  [1.4, 0.5],
  [2, 0.2],
];

/** The definition, written the plain way: the worst point's distance to the nearest sample. */
function reference(curve: Curve, points: readonly Point[], n: number): number {
  const s = sampleCurve(curve, n);
  return Math.max(...points.map((p) => Math.min(...s.map((q) => Math.hypot(...q.map((x, d) => x - p[d]!))))));
}

describe('missDistance', () => {
  it('is 0 for Catmull-Rom (it passes through its points, at samples that land on the knots)', () => {
    expect(missDistance(catmullRomSpline(pts), pts, 600)).toBe(0);
  });
  it('equals the plain definition for a Bézier curve, which misses its inner points', () => {
    const b = bezierSpline(pts);
    // squared distances and one sqrt against Math.hypot: equal to rounding
    expect(Math.abs(missDistance(b, pts, 600) - reference(b, pts, 600))).toBeLessThan(IDENTITY);
    expect(missDistance(b, pts, 600)).toBeGreaterThan(0.05);
  });
  it('works in any dimension, with any sample count, and is 0 for no points', () => {
    const line = linearSpline([
      [0, 0, 0],
      [2, 0, 0],
    ]);
    const far = [
      [1, 0, 3],
      [0.5, 4, 0],
    ];
    expect(Math.abs(missDistance(line, far, 8) - 4)).toBeLessThan(IDENTITY);
    expect(Math.abs(missDistance(line, far, 8) - reference(line, far, 8))).toBeLessThan(IDENTITY);
    expect(missDistance(line, [], 8)).toBe(0);
  });
  it('rejects points of another dimension and bad sample counts', () => {
    expect(() => missDistance(bezierSpline(pts), [[0, 0, 0]])).toThrow(
      'missDistance: points[0] has dimension 3, the curve 2',
    );
    expect(() => missDistance(bezierSpline(pts), pts, 0)).toThrow(
      'missDistance: samples must be an integer >= 1, got 0',
    );
  });
});
