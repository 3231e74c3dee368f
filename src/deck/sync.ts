import type { ParamValues, ParamSpec } from '../slides/kit/schema';
import { SLIDE_ID } from './codec';

/**
 * Speaker view ⇄ audience window, over a BroadcastChannel: same-origin by construction, so no
 * origin check is needed and nothing is posted to "*" (reveal's notes plugin does both wrong).
 * Messages are checked against their schema; values are validated again by the slide's spec.
 */
export type SyncMessage =
  | { type: 'slide'; id: string; step: number; sender: string }
  | { type: 'params'; id: string; values: unknown; sender: string }
  | { type: 'hello'; sender: string }
  | { type: 'clock'; id: string; index: number; state: ClockState; sender: string };

/** One clock of a slide as the other window must show it (deck/clock-sync.ts). */
export interface ClockState {
  t: number;
  playing: boolean;
  loop: boolean;
  speed: number;
}

function clockState(v: unknown): ClockState | null {
  if (typeof v !== 'object' || v === null) return null;
  const c = v as Record<string, unknown>;
  const finite = (x: unknown): x is number => typeof x === 'number' && Number.isFinite(x);
  if (!finite(c.t) || !finite(c.speed) || typeof c.playing !== 'boolean' || typeof c.loop !== 'boolean') return null;
  return { t: Math.min(1, Math.max(0, c.t)), playing: c.playing, loop: c.loop, speed: Math.min(8, Math.max(0.01, c.speed)) };
}

const CHANNEL = 'keyframing-deck';

export function parseSyncMessage(data: unknown): SyncMessage | null {
  if (typeof data !== 'object' || data === null) return null;
  const d = data as Record<string, unknown>;
  if (typeof d.sender !== 'string' || d.sender.length > 64) return null;
  const idOk = typeof d.id === 'string' && SLIDE_ID.test(d.id);
  if (d.type === 'slide' && idOk && typeof d.step === 'number' && Number.isInteger(d.step) && d.step >= 0 && d.step < 100)
    return { type: 'slide', id: d.id as string, step: d.step, sender: d.sender };
  if (d.type === 'params' && idOk && typeof d.values === 'object' && d.values !== null)
    return { type: 'params', id: d.id as string, values: d.values, sender: d.sender };
  if (d.type === 'hello') return { type: 'hello', sender: d.sender };
  if (d.type === 'clock' && idOk && typeof d.index === 'number' && Number.isInteger(d.index) && d.index >= 0 && d.index < 16) {
    const state = clockState(d.state);
    if (state) return { type: 'clock', id: d.id as string, index: d.index, state, sender: d.sender };
  }
  return null;
}

export class Sync {
  private readonly channel: BroadcastChannel | null;
  readonly sender = Math.random().toString(36).slice(2, 10);

  constructor(onMessage: (m: SyncMessage) => void) {
    let ch: BroadcastChannel | null;
    try {
      ch = typeof BroadcastChannel === 'function' ? new BroadcastChannel(CHANNEL) : null;
    } catch {
      ch = null; // opaque origins (sandboxed frames) may refuse it: no mirroring there
    }
    this.channel = ch;
    ch?.addEventListener('message', (e: MessageEvent) => {
      const m = parseSyncMessage(e.data);
      if (m && m.sender !== this.sender) onMessage(m);
    });
  }

  slide(id: string, step: number): void {
    this.flush(); // values due for the slide being left go first: the other window is still on it
    this.post({ type: 'slide', id, step, sender: this.sender });
  }

  /**
   * A drag changes the values in every frame: only the last values are posted, from a task of
   * their own after the current one (when the change came in an animation frame, after that
   * frame's paint), so the copy for the other window is not made inside the frame it delays.
   */
  params<S extends ParamSpec>(id: string, values: ParamValues<S>): void {
    const due = !this.due;
    this.due = { type: 'params', id, values, sender: this.sender };
    if (due) setTimeout(this.flush, 0);
  }

  private due: SyncMessage | null = null;

  private readonly flush = (): void => {
    const m = this.due;
    this.due = null;
    if (m) this.post(m);
  };

  /** A clock was played, paused, scrubbed, looped or sped up: the other window follows at once. */
  clock(id: string, index: number, state: ClockState): void {
    this.post({ type: 'clock', id, index, state, sender: this.sender });
  }

  hello(): void {
    this.post({ type: 'hello', sender: this.sender });
  }

  /** Stop mirroring (values still due are dropped). */
  close(): void {
    this.due = null;
    this.channel?.close();
  }

  private post(m: SyncMessage): void {
    try {
      this.channel?.postMessage(m);
    } catch {
      /* a closed channel: nothing to mirror to */
    }
  }
}
