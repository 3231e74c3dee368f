import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  clientToWorld,
  fitBounds,
  naturalAspect,
  worldToBox,
  worldToBoxInto,
} from '../../../src/scene/panel/mapping';
import { ROUND_TRIP } from '../../math/tolerances';

describe('fitBounds', () => {
  it('grows the short side so that one unit is as long across as up', () => {
    expect(fitBounds({ x: [-1, 1], y: [-1, 1] }, 400, 200, 'equal')).toEqual({ x: [-2, 2], y: [-1, 1] });
    expect(fitBounds({ x: [-1, 1], y: [-1, 1] }, 200, 400, 'equal')).toEqual({ x: [-1, 1], y: [-2, 2] });
    expect(fitBounds({ x: [0, 4], y: [0, 1] }, 400, 100, 'equal')).toEqual({ x: [0, 4], y: [0, 1] });
  });
  it('keeps the bounds when stretching', () => {
    expect(fitBounds({ x: [0, 1], y: [-5, 5] }, 300, 100, 'stretch')).toEqual({ x: [0, 1], y: [-5, 5] });
  });
  it('gives a finite, non-empty rectangle for degenerate bounds or a zero-size box', () => {
    const r = fitBounds({ x: [2, 2], y: [1, 1] }, 0, 0, 'equal');
    expect(r.x[1] - r.x[0]).toBeGreaterThan(0);
    expect(r.y[1] - r.y[0]).toBeGreaterThan(0);
    expect([...r.x, ...r.y].every(Number.isFinite)).toBe(true);
  });
});

describe('world ↔ box ↔ client', () => {
  const shown = { x: [-2, 2], y: [-1, 1] } as const;
  it('maps the corners exactly', () => {
    expect(worldToBox(shown, [-2, 1])).toEqual([0, 0]);
    expect(worldToBox(shown, [2, -1])).toEqual([1, 1]);
    expect(worldToBox(shown, [0, 0])).toEqual([0.5, 0.5]);
    const out = new Float64Array(2);
    expect(worldToBoxInto(shown, 0.3, -0.7, out)).toBe(out);
    expect([...out]).toEqual(worldToBox(shown, [0.3, -0.7]));
  });
  it('picks the same world point at any CSS scale of the box (reveal scales slides)', () => {
    const full = { left: 100, top: 50, width: 800, height: 400 };
    const half = { left: 50, top: 25, width: 400, height: 200 };
    expect(clientToWorld(shown, full, 100 + 600, 50 + 100)).toEqual([1, 0.5]);
    expect(clientToWorld(shown, half, 50 + 300, 25 + 50)).toEqual([1, 0.5]);
  });
  it('clientToWorld inverts worldToBox (seeded property)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -1e3, max: 1e3, noNaN: true }),
        fc.double({ min: -1e3, max: 1e3, noNaN: true }),
        fc.double({ min: 1, max: 4000, noNaN: true }),
        fc.double({ min: 1, max: 4000, noNaN: true }),
        (px, py, w, h) => {
          const s = fitBounds({ x: [-3, 5], y: [-2, 1] }, w, h, 'equal');
          const rect = { left: 13, top: 7, width: w * 0.37, height: h * 0.37 };
          const [fx, fy] = worldToBox(s, [px, py]);
          const [qx, qy] = clientToWorld(s, rect, rect.left + fx * rect.width, rect.top + fy * rect.height);
          const scale = Math.max(1, Math.abs(px), Math.abs(py));
          expect(Math.abs(qx - px) / scale).toBeLessThan(ROUND_TRIP);
          expect(Math.abs(qy - py) / scale).toBeLessThan(ROUND_TRIP);
        },
      ),
      { seed: 20261214, numRuns: 2000 },
    );
  });
});

describe('naturalAspect', () => {
  it('is the world rectangle’s shape for a round 2-D view, within 3:4 to 2:1', () => {
    expect(naturalAspect('2d', 'equal', { x: [0, 3], y: [0, 2] })).toBe(1.5);
    expect(naturalAspect('2d', 'equal', { x: [-1, 1], y: [-1, 1] })).toBe(1);
    expect(naturalAspect('2d', 'equal', { x: [0, 10], y: [0, 1] })).toBe(2);
    expect(naturalAspect('2d', 'equal', { x: [0, 1], y: [0, 10] })).toBe(0.75);
  });

  it('is 16:10 for a plot, 4:3 in 3-D, and 16:10 for an empty rectangle', () => {
    expect(naturalAspect('2d', 'stretch', { x: [0, 1], y: [0, 5] })).toBe(1.6);
    expect(naturalAspect('3d', 'equal', { x: [0, 1], y: [0, 1] })).toBeCloseTo(4 / 3, 15);
    expect(naturalAspect('2d', 'equal', { x: [0, 0], y: [0, 1] })).toBe(1.6);
    expect(naturalAspect('2d', 'equal', { x: [0, 1], y: [1, 1] })).toBe(1.6);
  });
});
