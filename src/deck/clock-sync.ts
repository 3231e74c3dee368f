import type { Mounted } from './mount';
import type { ClockState } from './sync';

/**
 * The clocks of the slide on screen, mirrored with the other window (speaker view ⇄ projector):
 * what a person does to a clock (play, pause, scrub, step, loop, speed) is sent with the clock's
 * time, and the other window takes the whole state at once, so both show the same t, paused or
 * playing. The frames' ticks are not sent: both clocks run on their own from the same state.
 */
export class ClockMirror {
  /** True while a remote state is applied: the change it makes is not sent back. */
  private applying = false;

  constructor(private readonly send: (id: string, index: number, state: ClockState) => void) {}

  /** Send every control change of `m`'s clocks; returns how to stop. */
  watch(m: Mounted): () => void {
    const offs = m.stage.clocks.map((c, i) =>
      c.onControl(() => {
        if (!this.applying) this.send(m.slide.id, i, { t: c.t, playing: c.playing, loop: c.loop, speed: c.speed });
      }),
    );
    return () => offs.forEach((off) => off());
  }

  /** Every clock's state of `m`, sent (a window that just joined catches up). */
  sendAll(m: Mounted): void {
    m.stage.clocks.forEach((c, i) => this.send(m.slide.id, i, { t: c.t, playing: c.playing, loop: c.loop, speed: c.speed }));
  }

  /** Show the other window's state of clock `index` of `m` (ignored when `m` has no such clock). */
  apply(m: Mounted, index: number, s: ClockState): void {
    const c = m.stage.clocks[index];
    if (!c) return;
    this.applying = true;
    try {
      if (c.loop !== s.loop) c.setLoop(s.loop);
      if (c.speed !== s.speed) c.setSpeed(s.speed);
      c.seek(s.t);
      if (s.playing) c.play();
      else c.pause();
    } finally {
      this.applying = false;
    }
  }
}
