import { describe, expect, it } from 'vitest';
import { bezierSpline, highestPoint, linearSpline } from '../../../src/math';

describe('highestPoint', () => {
  it('finds the top of a Bézier arch where the hodograph y is zero', () => {
    const c = bezierSpline([
      [-1.5, -0.7],
      [-0.9, 0.8],
      [0.7, 0.9],
      [1.5, -0.5],
    ]);
    const { u, value } = highestPoint(c);
    // independent: y′(u) = 0 solved from the quadratic hodograph 3[(1−u)²Δ1 + 2u(1−u)Δ2 + u²Δ3]
    const [d1, d2, d3] = [1.5, 0.1, -1.4];
    const a = d1 - 2 * d2 + d3;
    const b = 2 * (d2 - d1);
    const root = (-b - Math.sqrt(b * b - 4 * a * d1)) / (2 * a);
    expect(u).toBeCloseTo(root, 8);
    expect(value).toBeCloseTo(c.at(root)[1]!, 12);
  });
  it('returns an end when the curve rises to it', () => {
    const r = highestPoint(
      linearSpline([
        [0, 0],
        [1, 2],
      ]),
    );
    expect(r.u).toBe(1);
    expect(r.value).toBe(2);
  });
  it('rejects a coordinate the curve lacks', () => {
    expect(() =>
      highestPoint(
        linearSpline([
          [0, 0],
          [1, 1],
        ]),
        2,
      ),
    ).toThrow(/highestPoint: coordinate 2/);
  });
});
