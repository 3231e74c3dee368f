import { afterEach, describe, expect, it, vi } from 'vitest';
import { FrameRect } from '../../../src/scene/panel/frame-rect';

/**
 * The frame clock by hand: animation frames never run on their own here and the paint message
 * never arrives, as under heavy load, when Chrome runs the next frame before a waiting message.
 */
function frameClock(): { setTime(t: number): void } {
  const timeline = { currentTime: 0 };
  vi.stubGlobal('document', { timeline });
  vi.stubGlobal('requestAnimationFrame', () => 1);
  return {
    setTime(t) {
      timeline.currentTime = t;
    },
  };
}

/** An element whose box the test moves; it counts the reads. */
function element(): { el: Element; height: number; reads: number } {
  const box = { height: 791, reads: 0, el: null as unknown as Element };
  box.el = {
    getBoundingClientRect: () => {
      box.reads++;
      return { left: 92, top: 138, width: 1068, height: box.height } as DOMRect;
    },
  } as unknown as Element;
  return box;
}

afterEach(() => vi.unstubAllGlobals());

describe('FrameRect', () => {
  it('reads a box once per animation frame, however often it is asked for', () => {
    frameClock();
    const e = element();
    const r = new FrameRect(e.el);
    expect(r.get().height).toBe(791);
    expect(r.get().height).toBe(791);
    expect(e.reads).toBe(1);
  });

  it('reads it again in the next frame though the paint message has not come (a resize after the first read is seen)', () => {
    const clock = frameClock();
    const e = element();
    const r = new FrameRect(e.el);
    clock.setTime(1000);
    expect(r.get().height).toBe(791);
    e.height = 579; // the side column settled after that frame's read: the panel's ResizeObserver refits
    clock.setTime(1016.7);
    expect(r.get().height).toBe(579);
    expect(e.reads).toBe(2);
  });
});
