import { describe, expect, it } from 'vitest';
import {
  bezierSpline,
  catmullRomSpline,
  lagrangeCurve,
  linearSpline,
  naturalSpline,
} from '../../../src/math';
import { jointContinuity } from '../../../src/slides/curves-summary/mount';

const P = [
  [-1.8, -0.5],
  [-1.2, 0.5],
  [-0.6, 0.6],
  [0, -0.2],
  [0.6, -0.5],
  [1.2, 0.3],
  [1.8, 0.6],
];

describe('jointContinuity', () => {
  it('reads each scheme as the lecture says', () => {
    expect(jointContinuity(linearSpline(P))).toBe('C0');
    expect(jointContinuity(catmullRomSpline(P))).toBe('C1');
    expect(jointContinuity(naturalSpline(P))).toBe('C2');
    expect(jointContinuity(lagrangeCurve(P))).toBe('C∞');
    expect(jointContinuity(bezierSpline(P))).toBe('C0');
  });
});
