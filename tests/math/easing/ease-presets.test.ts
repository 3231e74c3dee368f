import { describe, expect, it } from 'vitest';
import { parabolicEase, presetPoints, PRESETS, sineEase } from '../../../src/math';
import { CENTRAL_DIFFERENCE, IDENTITY } from '../tolerances';

describe('speed-curve presets', () => {
  it('easeInOutQuad is the parabolic ease with t1 = t2 = ½; easeInOutSine is the sine ease', () => {
    const quad = PRESETS.find((p) => p.name === 'easeInOutQuad')!.profile;
    for (let i = 0; i <= 100; i++) {
      const t = i / 100;
      const ref = t < 0.5 ? 2 * t * t : 1 - 2 * (1 - t) ** 2; // Penner's easeInOutQuad
      expect(Math.abs(quad.distance(t) - ref)).toBeLessThan(IDENTITY);
      expect(Math.abs(quad.distance(t) - parabolicEase(0.5, 0.5).distance(t))).toBeLessThan(IDENTITY);
    }
    expect(PRESETS.find((p) => p.name === 'easeInOutSine')!.profile).toBe(sineEase);
    const inQuad = PRESETS.find((p) => p.name === 'easeInQuad')!.profile;
    for (const t of [0.1, 0.5, 0.9]) expect(Math.abs(inQuad.distance(t) - t * t)).toBeLessThan(IDENTITY);
  });
  it('every preset: exact ends, v = ds/dt and a = dv/dt by central differences, rest where it says so', () => {
    const h = 1e-5;
    for (const p of PRESETS) {
      const e = p.profile;
      expect(e.distance(0)).toBe(0);
      expect(e.distance(1)).toBe(1);
      for (const t of [0.13, 0.37, 0.61, 0.89]) {
        expect(Math.abs((e.distance(t + h) - e.distance(t - h)) / (2 * h) - e.velocity(t))).toBeLessThan(
          CENTRAL_DIFFERENCE * 1e3,
        );
        expect(Math.abs((e.velocity(t + h) - e.velocity(t - h)) / (2 * h) - e.acceleration(t))).toBeLessThan(
          CENTRAL_DIFFERENCE * 1e3,
        );
      }
      if (p.startsAtRest) expect(Math.abs(e.velocity(0))).toBeLessThan(IDENTITY);
      else expect(e.velocity(0)).toBeGreaterThan(0.5);
      if (p.endsAtRest) expect(Math.abs(e.velocity(1))).toBeLessThan(IDENTITY);
      else expect(e.velocity(1)).toBeGreaterThan(0.5);
    }
  });
  it('presetPoints samples s at equal inner times on the 1e-4 grid', () => {
    const pts = presetPoints(sineEase, 5);
    expect(pts.length).toBe(5);
    expect(pts[2]).toEqual([0.5, 0.5]);
    for (const [t, s] of pts) expect(Math.abs(s! - sineEase.distance(t!))).toBeLessThanOrEqual(5e-5 + 1e-12);
  });
});
