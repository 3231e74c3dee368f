/**
 * The one clock of a slide: normalised time t in [0, 1] over `duration` seconds. Every panel of
 * the slide reads it, so compared motions run in lockstep. The stage advances it each frame.
 */
export interface ClockOptions {
  /** Seconds for t to run from 0 to 1 at speed 1. */
  duration?: number;
  loop?: boolean;
  /** Start playing on mount (ignored under prefers-reduced-motion and in print). */
  autoplay?: boolean;
  /** Where t rests initially, and in print. */
  start?: number;
  /** Pause at the end this long (s) before looping, so the eye can see the arrival. */
  hold?: number;
}

export const SPEEDS = [0.25, 0.5, 1, 2] as const;

export class Clock {
  t: number;
  playing = false;
  loop: boolean;
  speed = 1;
  readonly duration: number;
  readonly hold: number;
  private held = 0;
  /**
   * While two windows mirror this clock (the speaker view and the projector, deck/channel/clock-sync.ts):
   * where it was at a moment both share, so that both compute t from the same start and stay in
   * lockstep however their frames fall. `at` is in this page's performance.now() milliseconds.
   */
  private anchor: { phase: number; at: number } | null = null;
  /** The frame time (performance.now() ms) the anchored clock's t was last computed for. */
  frameAt = 0;
  private readonly listeners = new Set<(t: number) => void>();
  private readonly stateListeners = new Set<() => void>();
  /** Told of what a person did (play, pause, seek, loop, speed), not of the frames' ticks. */
  private readonly controlListeners = new Set<() => void>();
  private readonly callTick = (cb: (t: number) => void): void => cb(this.t);

  constructor(opts: ClockOptions = {}) {
    this.duration = opts.duration && opts.duration > 0 ? opts.duration : 4;
    this.loop = opts.loop ?? true;
    this.hold = opts.hold ?? 0.6;
    this.t = clamp01(opts.start ?? 0);
  }

  /** Called with the new t whenever it changes (tick, seek). */
  onTick(cb: (t: number) => void): () => void {
    this.listeners.add(cb);
    return () => this.listeners.delete(cb);
  }

  /** Called when playing, loop or speed change (for the controls). */
  onState(cb: () => void): () => void {
    this.stateListeners.add(cb);
    return () => this.stateListeners.delete(cb);
  }

  /**
   * Called after every change a person makes (play, pause, seek, step, loop, speed), but not on the
   * ticks of playing: what another window needs to mirror this clock (deck/channel/clock-sync.ts).
   */
  onControl(cb: () => void): () => void {
    this.controlListeners.add(cb);
    return () => this.controlListeners.delete(cb);
  }

  play(): void {
    if (this.t >= 1 && !this.loop) this.t = 0;
    this.setPlaying(true);
  }

  pause(): void {
    this.setPlaying(false);
  }

  toggle(): void {
    if (this.playing) this.pause();
    else this.play();
  }

  setLoop(loop: boolean): void {
    this.loop = loop;
    this.emitState();
  }

  setSpeed(speed: number): void {
    this.speed = Number.isFinite(speed) && speed > 0 ? Math.min(speed, 8) : 1;
    this.emitState();
  }

  seek(t: number): void {
    this.t = clamp01(t);
    this.held = 0;
    this.emit();
    this.emitControl();
  }

  /** Move by a step of time in seconds (the J/L keys), pausing first. */
  step(seconds: number): void {
    this.pause();
    this.seek(this.t + seconds / this.duration);
  }

  /**
   * Seconds of clock time into the cycle: t · duration, plus the time held at the end (a looping
   * clock rests `hold` at t = 1 before it starts again). What `anchorAt` takes.
   */
  get phase(): number {
    return this.t * this.duration + (this.t >= 1 ? this.held : 0);
  }

  /**
   * From now on (until `anchorAt(null)`) t is `phase` at time `at` (performance.now() ms) plus the
   * time since, at the clock's speed: what two mirrored windows share. Playing then follows the
   * frames' time stamps exactly, without the cap on a slow frame's step.
   */
  anchorAt(anchor: { phase: number; at: number } | null): void {
    this.anchor =
      anchor && Number.isFinite(anchor.phase) && Number.isFinite(anchor.at) ? { ...anchor } : null;
    if (this.anchor) this.frameAt = this.anchor.at; // t is the anchor's until the next frame
  }

  /** The anchor set by `anchorAt`, or null. */
  get anchored(): { phase: number; at: number } | null {
    return this.anchor ? { ...this.anchor } : null;
  }

  /**
   * Advance by dt seconds of wall time; the stage calls this every frame while playing, with the
   * frame's time stamp `now` (performance.now() ms), which an anchored clock reads instead.
   */
  advance(dt: number, now?: number): void {
    if (this.playing && this.anchor && now !== undefined) return this.follow(now);
    if (!this.playing || !(dt > 0)) return;
    const step = Math.min(dt, 0.1) * this.speed; // a background tab must not jump the motion
    if (this.t >= 1) {
      if (!this.loop) return this.pause();
      this.held += step;
      if (this.held < this.hold) return;
      this.held = 0;
      this.t = 0;
    } else {
      this.t = Math.min(1, this.t + step / this.duration);
    }
    this.emit();
  }

  /** t from the anchor at time `now`: the phase, wrapped round a looping clock's cycle. */
  private follow(now: number): void {
    const a = this.anchor!;
    this.frameAt = now;
    let p = a.phase + (Math.max(0, now - a.at) / 1000) * this.speed;
    if (this.loop) p %= this.duration + this.hold;
    else if (p >= this.duration) {
      this.t = 1;
      this.held = 0;
      this.emit();
      return this.pause();
    }
    this.t = Math.min(1, p / this.duration);
    this.held = Math.max(0, p - this.duration);
    this.emit();
  }

  private setPlaying(p: boolean): void {
    if (this.playing === p) return;
    this.playing = p;
    this.emitState();
  }

  private emit(): void {
    this.listeners.forEach(this.callTick); // a bound callback: no iterator, no closure per tick
  }

  private emitState(): void {
    for (const cb of this.stateListeners) cb();
    this.emitControl();
  }

  private emitControl(): void {
    for (const cb of this.controlListeners) cb();
  }

  dispose(): void {
    this.listeners.clear();
    this.stateListeners.clear();
    this.controlListeners.clear();
    this.playing = false;
  }
}

function clamp01(x: number): number {
  return Number.isFinite(x) ? Math.min(1, Math.max(0, x)) : 0;
}
