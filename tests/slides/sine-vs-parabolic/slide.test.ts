import { describe, expect, it } from 'vitest';
import { constantSpeed, largestGap, parabolicEase, sineEase } from '../../../src/math';
import { GAP_ANSWERS, gapAnswer } from '../../../src/slides/sine-vs-parabolic/slide';

describe('sine-vs-parabolic: the prediction "how far apart do they get?"', () => {
  it('with the defaults t1 = 0.3, t2 = 0.7 the answer is "under 5 %": 1.3 % of the path', () => {
    const g = Math.abs(largestGap(sineEase, parabolicEase(0.3, 0.7)).gap);
    expect(g).toBeGreaterThan(0.012);
    expect(g).toBeLessThan(0.014);
    expect(gapAnswer(g)).toBe('small');
  });
  it('t1 = 0, t2 = 1 is constant speed: about a tenth (sine − t peaks at 0.105, t = 0.22)', () => {
    expect(parabolicEase(0, 1).distance(0.4)).toBeCloseTo(constantSpeed.distance(0.4), 12);
    const g = Math.abs(largestGap(sineEase, parabolicEase(0, 1)).gap);
    // at the peak π/2·sin(πt) = 1, t = asin(2/π)/π; the gap is t − (1 − cos πt)/2 there
    const t = Math.asin(2 / Math.PI) / Math.PI;
    expect(g).toBeCloseTo(t - (1 - Math.cos(Math.PI * t)) / 2, 6);
    expect(gapAnswer(g)).toBe('tenth');
  });
  it('the buckets split at 5 % and 17.5 %, each option has words', () => {
    expect([0, 0.0499, 0.05, 0.1749, 0.175, 1].map(gapAnswer)).toEqual([
      'small',
      'small',
      'tenth',
      'tenth',
      'quarter',
      'quarter',
    ]);
    expect(Object.keys(GAP_ANSWERS).sort()).toEqual(['quarter', 'small', 'tenth']);
  });
});
