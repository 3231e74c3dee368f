import type { Clock } from '../../scene/host';
import type { Mounted } from '../state/mount';
import type { ClockState } from './sync';

/**
 * The clocks of the slide on screen, mirrored with the other window (speaker view ⇄ projector):
 * what a person does to a clock (play, pause, scrub, step, loop, speed) is sent with the clock's
 * time, and the other window takes the whole state at once, so both show the same t, paused or
 * playing. The frames' ticks are not sent. While paired, a playing clock is anchored: both windows
 * compute its t from one shared start (its phase at a wall time, `Clock.anchorAt`), so they stay
 * in lockstep between changes however their frames fall, and the message's own delay is made up.
 */
export class ClockMirror {
  /** True while a remote state is applied: the change it makes is not sent back. */
  private applying = false;

  constructor(
    private readonly send: (id: string, index: number, state: ClockState) => void,
    /** Whether there is another window to stay in lockstep with (unpaired clocks are left alone). */
    private readonly paired: () => boolean = () => true,
  ) {}

  /** Send every control change of `m`'s clocks; returns how to stop. */
  watch(m: Mounted): () => void {
    const offs = m.stage.clocks.map((c, i) =>
      c.onControl(() => {
        if (!this.applying) this.send(m.slide.id, i, this.stateOf(c));
      }),
    );
    return () => offs.forEach((off) => off());
  }

  /** Every clock's state of `m`, sent (a window that just joined, or followed this one to a slide, catches up). */
  sendAll(m: Mounted): void {
    m.stage.clocks.forEach((c, i) => this.send(m.slide.id, i, this.stateOf(c)));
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
      c.anchorAt(
        s.playing && s.anchor ? { phase: s.anchor.phase, at: s.anchor.wall - performance.timeOrigin } : null,
      );
    } finally {
      this.applying = false;
    }
  }

  /**
   * The clocks of `m` as they are now, to be given to the same slide mounted again (a theme
   * change remounts it): returns how to restore them there, without sending anything.
   */
  carry(m: Mounted): (again: Mounted) => void {
    const states = m.stage.clocks.map((c): ClockState => {
      const a = c.anchored;
      const state: ClockState = { t: c.t, playing: c.playing, loop: c.loop, speed: c.speed };
      if (a) state.anchor = { phase: a.phase, wall: performance.timeOrigin + a.at };
      return state;
    });
    return (again) => states.forEach((s, i) => this.apply(again, i, s));
  }

  /** The clock's state to send; a playing clock is anchored here first, at its phase now. */
  private stateOf(c: Clock): ClockState {
    const state: ClockState = { t: c.t, playing: c.playing, loop: c.loop, speed: c.speed };
    if (!c.playing || !this.paired()) {
      c.anchorAt(null);
      return state;
    }
    const at = performance.now();
    const phase = c.phase;
    c.anchorAt({ phase, at });
    state.anchor = { phase, wall: performance.timeOrigin + at };
    return state;
  }
}
