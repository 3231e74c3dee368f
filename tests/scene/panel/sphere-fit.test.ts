import fc from 'fast-check';
import { PerspectiveCamera, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { farthest, sphereDistance } from '../../../src/scene/panel/sphere-fit';
import { IDENTITY } from '../../math/tolerances';

/**
 * The independent reference: a real three.js camera at the distance, looking at the centre, and
 * the sphere's outline (the points where the lines from the eye touch it) projected. Every point
 * of the outline must be in view (|NDC| ≤ 1) and one must reach the narrower edge.
 */
function outlineReach(radius: number, fov: number, aspect: number, d: number): { x: number; y: number } {
  const camera = new PerspectiveCamera(fov, aspect, 0.001, 1000);
  camera.position.set(0, 0, d);
  camera.lookAt(0, 0, 0);
  camera.updateMatrixWorld();
  // the tangent circle: seen from the eye at half angle asin(r / d), it lies at depth r² / d
  // in front of the centre, radius r·sqrt(1 − r²/d²)
  const z = (radius * radius) / d;
  const rho = radius * Math.sqrt(1 - (radius * radius) / (d * d));
  let x = 0;
  let y = 0;
  for (let i = 0; i < 720; i++) {
    const a = (i / 720) * 2 * Math.PI;
    const v = new Vector3(rho * Math.cos(a), rho * Math.sin(a), z).project(camera);
    x = Math.max(x, Math.abs(v.x));
    y = Math.max(y, Math.abs(v.y));
  }
  return { x, y };
}

describe('sphereDistance', () => {
  it('is r / sin(fov / 2) for a view at least as wide as tall (the vertical field is the narrower)', () => {
    expect(sphereDistance(1, 60, 1)).toBeCloseTo(2, 12);
    expect(sphereDistance(1, 60, 16 / 9)).toBeCloseTo(2, 12);
    expect(Math.abs(sphereDistance(1.5, 40, 4 / 3) - 1.5 / Math.sin((20 * Math.PI) / 180))).toBeLessThan(
      IDENTITY,
    );
  });

  it('stands farther back for a view taller than wide (the horizontal field is the narrower)', () => {
    const half = Math.atan(Math.tan((20 * Math.PI) / 180) * 0.5);
    expect(Math.abs(sphereDistance(1, 40, 0.5) - 1 / Math.sin(half))).toBeLessThan(IDENTITY);
    expect(sphereDistance(1, 40, 0.5)).toBeGreaterThan(sphereDistance(1, 40, 1));
  });

  it('puts the whole sphere in a three.js camera’s view, touching its narrower edges (seeded)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 0.05, max: 20, noNaN: true }),
        fc.double({ min: 10, max: 120, noNaN: true }),
        fc.double({ min: 0.3, max: 3, noNaN: true }),
        (r, fov, aspect) => {
          const d = sphereDistance(r, fov, aspect);
          const { x, y } = outlineReach(r, fov, aspect, d);
          expect(Math.max(x, y)).toBeLessThanOrEqual(1 + 1e-9);
          // the narrower direction is touched (720 samples of the outline: within 1e-4 of the edge)
          expect(Math.max(x, y)).toBeGreaterThan(1 - 1e-4);
        },
      ),
      { seed: 14, numRuns: 200 },
    );
  });

  it('names the function and the rule for a radius, field or aspect it cannot fit', () => {
    expect(() => sphereDistance(0, 40, 1)).toThrow(/sphereDistance: radius/);
    expect(() => sphereDistance(1, 180, 1)).toThrow(RangeError);
    expect(() => sphereDistance(1, 40, Number.NaN)).toThrow(RangeError);
  });
});

describe('farthest', () => {
  it('is the largest distance from the centre, exactly at a point, and 0 for none', () => {
    expect(
      farthest([
        [3, 4, 0],
        [1, 0, 0],
      ]),
    ).toBe(5);
    expect(farthest([[1, 1, 1]], [1, 1, 4])).toBe(3);
    expect(farthest([])).toBe(0);
  });
});
