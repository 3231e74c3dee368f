import { describe, expect, it } from 'vitest';
import { Arrow } from '../../../src/scene/marks/arrow';
import { FLOAT32 as F32 } from '../../math/tolerances';

/** The points a polyline holds: its position attribute stores each point twice (the ribbon's two sides). */
function points(line: {
  geometry: { getAttribute(n: string): { array: ArrayLike<number> } };
  pointCount: number;
}): number[][] {
  const pos = line.geometry.getAttribute('position').array;
  return Array.from({ length: line.pointCount }, (_, i) => [pos[6 * i]!, pos[6 * i + 1]!]);
}

describe('Arrow.set', () => {
  it('draws the shaft a → b and two barbs of length h at ±0.45 rad from the shaft, meeting at the tip', () => {
    const arrow = new Arrow({ width: 5 });
    const head = arrow.children[0] as unknown as Parameters<typeof points>[0];
    arrow.set([0.5, -1], [2.5, 0.5], 0.3);
    const shaft = points(arrow);
    expect(shaft).toHaveLength(2);
    expect(shaft[0]![0]).toBeCloseTo(0.5, 6);
    expect(shaft[0]![1]).toBeCloseTo(-1, 6);
    const h = points(head);
    expect(h).toHaveLength(3);
    const back = Math.atan2(-1.5, -2); // the direction from the tip back along the shaft
    const signs: number[] = [];
    for (const i of [0, 2]) {
      const dx = h[i]![0]! - 2.5;
      const dy = h[i]![1]! - 0.5;
      expect(Math.hypot(dx, dy)).toBeCloseTo(0.3, 5);
      // each barb is turned by 0.45 rad from "back", the two to opposite sides
      let d = Math.atan2(dy, dx) - back;
      d = Math.atan2(Math.sin(d), Math.cos(d));
      expect(Math.abs(Math.abs(d) - 0.45)).toBeLessThan(F32);
      signs.push(Math.sign(d));
    }
    expect(signs[0]! * signs[1]!).toBe(-1);
    expect(Math.abs(h[1]![0]! - 2.5) + Math.abs(h[1]![1]! - 0.5)).toBeLessThan(F32);
  });
  it('keeps the barbs at most 40 % of a short shaft, and draws nothing for a zero or non-finite vector', () => {
    const arrow = new Arrow({ width: 5 });
    const head = arrow.children[0] as unknown as Parameters<typeof points>[0];
    arrow.set([0, 0], [0.1, 0], 1);
    const h = points(head);
    expect(Math.hypot(h[0]![0]! - 0.1, h[0]![1]!)).toBeCloseTo(0.04, 6);
    arrow.set([1, 1], [1, 1], 0.2);
    expect(arrow.pointCount).toBe(0);
    expect(head.pointCount).toBe(0);
    arrow.set([0, 0], [NaN, 1], 0.2);
    expect(arrow.pointCount).toBe(0);
  });
});
