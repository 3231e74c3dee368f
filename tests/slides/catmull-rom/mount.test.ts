import { describe, expect, it } from 'vitest';
import { cardinalTension, slideSpline } from '../../../src/slides/catmull-rom/mount';

const P = [
  [-1.9, -0.5],
  [-1.2, 0.6],
  [-0.4, -0.3],
  [0.4, 0.7],
];

describe('cardinalTension', () => {
  it('maps the lecture s to c = 1 − 2s', () => {
    expect(cardinalTension(0.5)).toBe(0);
    expect(cardinalTension(0)).toBe(1);
    expect(cardinalTension(1)).toBe(-1);
  });
});

describe('slideSpline', () => {
  it('uses the dragged extra points as p0 and p(n+1)', () => {
    const c = slideSpline(P, 0.5, 'extra points', [
      [-2, -1],
      [1, 1],
    ]);
    expect(c.before).toEqual([-2, -1]);
    expect(c.after).toEqual([1, 1]);
  });

  it('extrapolates otherwise, and passes through every point exactly', () => {
    const c = slideSpline(P, 0.3, 'extrapolate', []);
    P.forEach((p, i) => expect(c.at(i / (P.length - 1))).toEqual(p));
  });
});
