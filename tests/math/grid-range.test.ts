import { describe, expect, it } from 'vitest';
import { gridRange, spatialKeyframes } from '../../src/math';

describe('gridRange', () => {
  it('of an affine map over a box: the extremes at the corners, exactly', () => {
    const r = gridRange(([x, y, z]) => [x! + 2 * y! - z!, -x!], [-1, -1, -1], [1, 2, 3], 4);
    expect(r.min).toEqual([-1 - 2 - 3, -1]);
    expect(r.max).toEqual([1 + 4 + 1, 1]);
    expect(r.argmax[0]).toEqual([1, 2, -1]);
  });

  it("shows a blend leaving its keys' range: spatial keyframing's θ1 above every key's", () => {
    // the slide's markers and key θ1 (10°, 60°, −70°, 130°)
    const markers = [
      [-1, -0.6, -0.6],
      [1, -0.6, -0.6],
      [0, -0.6, 1],
      [0, 0.9, 0],
    ];
    const blend = spatialKeyframes(markers, [[10], [60], [-70], [130]]);
    const r = gridRange((x) => blend(x), [-1.2, -0.6, -1.2], [1.2, 1.2, 1.2], 12);
    expect(r.max[0]!).toBeGreaterThan(130); // overshoot: no key is above 130°
    expect(r.min[0]!).toBeLessThan(-70);
    // the grid holds the markers' values exactly where a marker is a grid point: (0, 0.9, 0)
    expect(blend([0, 0.9, 0])[0]).toBeCloseTo(130, 9);
  });

  it('rejects mismatched bounds and a step count below 1', () => {
    expect(() => gridRange(() => [0], [0], [1, 2], 2)).toThrow(/gridRange: lo and hi/);
    expect(() => gridRange(() => [0], [0], [1], 0)).toThrow(/gridRange: steps/);
  });
});
