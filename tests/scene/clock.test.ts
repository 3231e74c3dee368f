import { describe, expect, it } from 'vitest';
import { Clock } from '../../src/scene/clock';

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
