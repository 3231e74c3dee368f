import { describe, expect, it } from 'vitest';
import { Clock } from '../../../src/scene/render/clock';
import { IDENTITY } from '../../math/tolerances';

describe('Clock.onControl', () => {
  it('hears every change a person makes, and not the ticks of playing', () => {
    const c = new Clock({ duration: 4, loop: true });
    let heard = 0;
    c.onControl(() => heard++);
    c.play();
    expect(heard).toBe(1);
    for (let i = 0; i < 30; i++) c.advance(1 / 60);
    expect(heard).toBe(1); // ticks are not controls
    c.pause();
    c.seek(0.85);
    c.setLoop(false);
    c.setSpeed(2);
    expect(heard).toBe(5);
    expect(c.t).toBe(0.85);
    c.step(0.4); // pause (already paused: no change) then seek
    expect(heard).toBe(6);
    expect(c.t).toBe(0.95);
  });

  it('stops hearing after the clock is disposed', () => {
    const c = new Clock();
    let heard = 0;
    c.onControl(() => heard++);
    c.dispose();
    c.seek(0.5);
    expect(heard).toBe(0);
  });
});

describe('Clock.anchorAt: two windows compute t from one shared start', () => {
  it("follows the frames' time stamps from the anchor: exact at the anchor, linear after, at the clock's speed", () => {
    const c = new Clock({ duration: 4, loop: true, hold: 0.6 });
    c.play();
    c.anchorAt({ phase: 1, at: 1000 });
    c.advance(1 / 60, 1000);
    expect(c.t).toBe(0.25);
    c.advance(1 / 60, 1500);
    expect(c.t).toBeCloseTo(1.5 / 4, 12);
    c.setSpeed(2);
    c.advance(1 / 60, 2000);
    expect(c.t).toBeCloseTo((1 + 1 * 2) / 4, 12);
  });

  it('a looping clock holds at t = 1 for `hold`, then starts again: its cycle is duration + hold', () => {
    const c = new Clock({ duration: 4, loop: true, hold: 0.6 });
    c.play();
    c.anchorAt({ phase: 0, at: 0 });
    c.advance(0.1, 4300); // 0.3 s into the hold
    expect(c.t).toBe(1);
    expect(c.phase).toBeCloseTo(4.3, 12);
    c.advance(0.1, 4600 + 1000); // one second into the next cycle
    expect(c.t).toBeCloseTo(0.25, 12);
  });

  it('a clock that does not loop stops at its end, paused', () => {
    const c = new Clock({ duration: 4, loop: false });
    c.play();
    c.anchorAt({ phase: 3.5, at: 0 });
    c.advance(0.1, 600);
    expect(c.t).toBe(1);
    expect(c.playing).toBe(false);
  });

  it('two clocks with one anchor agree at every shared moment, however their frames fall (no cap on a slow frame)', () => {
    const a = new Clock({ duration: 3, loop: true, hold: 0.6 });
    const b = new Clock({ duration: 3, loop: true, hold: 0.6 });
    for (const c of [a, b]) {
      c.play();
      c.anchorAt({ phase: 0.4, at: 100 });
    }
    // a at 60 frames a second; b at an uneven, slow rate (frames up to 250 ms apart).
    let tb = 100;
    for (let ta = 100; ta < 8000; ta += 1000 / 60) {
      a.advance(1 / 60, ta);
      while (tb + 250 <= ta) {
        tb += 97 + (tb % 153);
        b.advance(0.25, tb);
      }
    }
    const t = 8000;
    a.advance(0.016, t);
    b.advance(0.25, t);
    expect(Math.abs(a.t - b.t)).toBeLessThan(IDENTITY);
    expect(a.phase).toBeCloseTo((0.4 + 7.9) % 3.6, 9);
  });

  it('without an anchor a slow frame still moves t by at most 0.1 s (a background tab must not jump)', () => {
    const c = new Clock({ duration: 4, loop: true });
    c.play();
    c.advance(5, 5000);
    expect(c.t).toBeCloseTo(0.1 / 4, 12);
    c.anchorAt({ phase: Number.NaN, at: 0 }); // refused: stays unanchored
    c.advance(5, 10000);
    expect(c.t).toBeCloseTo(0.2 / 4, 12);
  });
});
