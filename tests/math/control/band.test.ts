import { describe, expect, it } from 'vitest';
import { catmullRomSpline, distanceFromPolyline, distanceToSegment, linearSpline } from '../../../src/math';
import { IDENTITY } from '../tolerances';

describe('distanceToSegment', () => {
  it('is the perpendicular distance inside the segment and the end distance outside it', () => {
    expect(distanceToSegment([0.5, 2], [0, 0], [1, 0])).toBeCloseTo(2, 14);
    expect(distanceToSegment([4, 4], [0, 0], [1, 0])).toBeCloseTo(5, 14);
    expect(distanceToSegment([3, 4], [0, 0], [0, 0])).toBeCloseTo(5, 14);
  });
});

describe('distanceFromPolyline', () => {
  const pts = [
    [-1.9, -0.5],
    [-1.2, 0.6],
    [-0.4, -0.3],
    [0.4, 0.7],
  ];
  it('is 0 for the polyline itself and for tension 0 (zero tangents run along the chords)', () => {
    expect(distanceFromPolyline(linearSpline(pts), pts)).toBeLessThan(IDENTITY);
    expect(distanceFromPolyline(catmullRomSpline(pts, { tension: 0 }), pts)).toBeLessThan(IDENTITY);
  });
  it('grows with the tension', () => {
    const d = [0.25, 0.5, 1].map((tension) => distanceFromPolyline(catmullRomSpline(pts, { tension }), pts));
    expect(d[0]).toBeGreaterThan(0);
    expect(d[1]).toBeGreaterThan(d[0]!);
    expect(d[2]).toBeGreaterThan(d[1]!);
  });
  it('of a straight curve against one far point is its distance to the nearest curve point bound', () => {
    const line = linearSpline([
      [0, 1],
      [1, 1],
    ]);
    expect(distanceFromPolyline(line, [[0, 0]])).toBeCloseTo(Math.SQRT2, 12);
  });
  it('names the rule on bad input', () => {
    expect(() => distanceFromPolyline(linearSpline(pts), [[0, 0, 0]])).toThrow(
      /distanceFromPolyline: vertices\[0\]/,
    );
  });
});
