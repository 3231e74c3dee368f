import { describe, expect, it } from 'vitest';
import { bellRegion, firstDegreeAbove, rungeFit } from '../../../src/math';
import { SAMPLING } from '../tolerances';

describe('rungeFit', () => {
  it('n = 2: the worst error is on the flanks at x = ±0.40, about the spline’s', () => {
    const f = rungeFit(2);
    expect(f.region).toBe('flank');
    expect(Math.abs(f.lagrange.x)).toBeGreaterThan(0.39);
    expect(Math.abs(f.lagrange.x)).toBeLessThan(0.42);
    expect(f.ratio).toBeLessThan(1.2);
  });

  it('n = 4, 6, 8: the worst error is in the flat ends, and grows against the spline', () => {
    const r = [4, 6, 8].map(rungeFit);
    r.forEach((f) => expect(f.region).toBe('ends'));
    expect(r[0]!.ratio).toBeLessThan(r[1]!.ratio);
    expect(r[1]!.ratio).toBeLessThan(r[2]!.ratio);
    // the published Runge value at n = 8 (see runge.ts)
    expect(Math.abs(r[2]!.lagrange.error - 1.045)).toBeLessThan(SAMPLING + 5e-4);
  });

  it('n = 8 is the first degree whose error exceeds the bell’s height 1', () => {
    expect(firstDegreeAbove(1)).toBe(8);
    expect(rungeFit(7).lagrange.error).toBeLessThan(1);
    expect(firstDegreeAbove(100)).toBeNull();
  });

  it('bellRegion splits |x| at 0.1 and 0.6 (f(0.6) = 0.1)', () => {
    expect([0, -0.05, 0.1, 0.59, -0.6, 1].map(bellRegion)).toEqual([
      'peak',
      'peak',
      'flank',
      'flank',
      'ends',
      'ends',
    ]);
    expect(() => bellRegion(NaN)).toThrow(/bellRegion: x/);
  });
});
