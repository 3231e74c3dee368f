import { describe, expect, it } from 'vitest';
import { bezierSpline, catmullRomSpline, sampleCurve } from '../../src/math';
import { missDistance } from '../../src/slides/choosing-a-curve';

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
function reference(curve: ReturnType<typeof bezierSpline>, n: number): number {
  const s = sampleCurve(curve, n);
  return Math.max(...pts.map((p) => Math.min(...s.map((q) => Math.hypot(q[0]! - p[0]!, q[1]! - p[1]!)))));
}

describe('missDistance', () => {
  it('is 0 for Catmull-Rom (it passes through its points, at samples that land on the knots)', () => {
    expect(missDistance(catmullRomSpline(pts), pts, 600)).toBe(0);
  });
  it('equals the plain definition for a Bézier curve, which misses its inner points', () => {
    const b = bezierSpline(pts);
    // squared distances and one sqrt against Math.hypot: equal to rounding
    expect(Math.abs(missDistance(b, pts, 600) - reference(b, 600))).toBeLessThan(1e-12);
    expect(missDistance(b, pts, 600)).toBeGreaterThan(0.05);
  });
});
