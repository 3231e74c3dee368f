import { describe, expect, it } from 'vitest';
import { catmullRomSpline, keyframeSchedule } from '../../../src/math';

describe('keyframeSchedule', () => {
  it('5 keys with 4 in-betweens per gap: 21 frames, keys at frames 0, 5, 10, 15, 20, 16 in-betweens', () => {
    const f = keyframeSchedule(5, 4);
    expect(f).toHaveLength(21);
    expect(f.filter((x) => x.key).map((x) => x.frame)).toEqual([0, 5, 10, 15, 20]);
    expect(f.filter((x) => !x.key)).toHaveLength(16);
    // evenly counted: one equal step of u per frame, ends exact
    f.forEach((x, i) => expect(x.u).toBe(i / 20));
    expect(f[20]!.u).toBe(1);
  });

  it('a key frame lands exactly on its key of a spline through the keys', () => {
    const keys = [
      [-1.6, -0.45],
      [-0.8, 0.55],
      [0, -0.25],
      [0.8, 0.6],
      [1.6, -0.35],
    ];
    const c = catmullRomSpline(keys);
    keyframeSchedule(5, 4)
      .filter((x) => x.key)
      .forEach((x, i) => expect(c.at(x.u)).toEqual(keys[i]));
  });

  it('no in-betweens: every frame is a key', () => {
    expect(keyframeSchedule(3, 0).map((x) => [x.u, x.key])).toEqual([
      [0, true],
      [0.5, true],
      [1, true],
    ]);
  });

  it('rejects too few keys or a fractional count, naming the argument', () => {
    expect(() => keyframeSchedule(1, 4)).toThrow(/keyframeSchedule: keys/);
    expect(() => keyframeSchedule(5, 1.5)).toThrow(/keyframeSchedule: perGap/);
  });
});
