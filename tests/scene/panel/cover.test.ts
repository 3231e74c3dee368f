import { describe, expect, it } from 'vitest';
import type { Box } from '../../../src/scene/render/renderer';
import { coverOf } from '../../../src/scene/panel/cover';

const box = (left: number, top: number, width: number, height: number): Box => ({ left, top, width, height });

describe('coverOf', () => {
  it('is the whole-pixel box around the panels, clipped to the window', () => {
    expect(coverOf([box(10.5, 20.2, 100, 50), box(200, 10, 40.3, 30)], 1280, 720)).toEqual(
      box(10, 10, 231, 61),
    );
    expect(coverOf([box(-30, -5, 100, 50), box(1200, 700, 200, 100)], 1280, 720)).toEqual(
      box(0, 0, 1280, 720),
    );
  });
  it('leaves out empty boxes and the boxes skip names (flat panels); null when nothing is left on screen', () => {
    const rects = [box(0, 0, 100, 100), box(300, 300, 0.5, 80), box(500, 400, 100, 100)];
    expect(coverOf(rects, 1280, 720, (i) => i === 2)).toEqual(box(0, 0, 100, 100));
    expect(coverOf(rects, 1280, 720, (i) => i !== 1)).toBeNull();
    expect(coverOf([box(2000, 0, 100, 100)], 1280, 720)).toBeNull();
    expect(coverOf([], 1280, 720)).toBeNull();
  });
  it('writes into the box it is given, so that a frame allocates nothing', () => {
    const out = box(0, 0, 0, 0);
    expect(coverOf([box(1, 2, 3, 4)], 1280, 720, undefined, out)).toBe(out);
    expect(out).toEqual(box(1, 2, 3, 4));
  });
});
