import { describe, expect, it } from 'vitest';
import { spatialKeyframes } from '../../../src/math';
import { IDENTITY, NEAR_MARKER } from '../tolerances';

describe('spatialKeyframes', () => {
  const markers = [
    [0, 0, 0],
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
    [1, 1, 1],
  ];
  const poses = [
    [0, 0],
    [1, 0.5],
    [0.2, 2],
    [3, 1],
    [-1, 0],
  ];
  it('is exact at every marker (bit for bit) and smooth between', () => {
    const f = spatialKeyframes(markers, poses);
    markers.forEach((m, i) => expect(f(m)).toEqual(poses[i]));
    const near = f([1e-9, 0, 0]);
    near.forEach((x, d) => expect(Math.abs(x - poses[0]![d]!)).toBeLessThan(NEAR_MARKER));
  });
  it('reproduces a linear pose field exactly (linear polynomial term)', () => {
    const lin = (p: readonly number[]) => [2 * p[0]! - p[1]! + 3 * p[2]! + 1];
    const f = spatialKeyframes(markers, markers.map(lin));
    const x = [0.3, 0.7, -0.2];
    expect(Math.abs(f(x)[0]! - lin(x)[0]!)).toBeLessThan(IDENTITY);
  });
  it('one marker is a constant pose, two markers in 3-D interpolate along their line', () => {
    expect(spatialKeyframes([[1, 2, 3]], [[5, 6]])([9, 9, 9])).toEqual([5, 6]);
    const f = spatialKeyframes(
      [
        [0, 0, 0],
        [2, 0, 0],
      ],
      [[0], [1]],
    );
    expect(Math.abs(f([1, 0, 0])[0]! - 0.5)).toBeLessThan(IDENTITY);
  });
  it('rejects bad input', () => {
    expect(() =>
      spatialKeyframes(
        [
          [0, 0],
          [1, 1],
          [0, 0],
        ],
        [[0], [1], [2]],
      ),
    ).toThrow('spatialKeyframes: markers[0] and markers[2] coincide');
    expect(() => spatialKeyframes([[0, 0]], [[0], [1]])).toThrow(
      'spatialKeyframes: needs one pose per marker',
    );
    expect(() => spatialKeyframes([[0, 0]], [[0]])([0])).toThrow(
      'spatialKeyframes: position has dimension 1, expected 2',
    );
  });
});
