import type { ParamValues, ParamSpec } from '../../slides/kit/schema';
import { SLIDE_ID } from '../url/codec';

/**
 * Speaker view ⇄ the window that opened it, over a BroadcastChannel. Every page of the origin may
 * open a BroadcastChannel (on a shared `user.github.io` that is every other project too), so the
 * pair is private by a random key: the audience window makes it when it opens the speaker view and
 * hands it over in the speaker view's URL (`?speaker&pair=<key>`); the channel's name carries the
 * key and so does every message, and a message without the pair's key is ignored. A window without
 * a key (an embed, a second tab, a speaker view opened by hand) joins no channel at all.
 *
 * Order: every message carries a Lamport clock (`seq`) and its sender. Each kind of message is a
 * last-writer-wins register: a message is applied only when its (seq, sender) is later than the
 * last one this window wrote or applied of that kind, so → in one window and ← in the other at the
 * same moment end with both on the same slide. Floods: what arrives is kept, the latest per kind,
 * and handed on at most once per animation frame; what arrives faster is dropped.
 *
 * Messages are checked against their schema; values are validated again by the slide's spec.
 */
export type SyncMessage =
  | { type: 'slide'; id: string; step: number; sender: string; key?: string; seq?: number }
  | { type: 'params'; id: string; values: unknown; sender: string; key?: string; seq?: number }
  | { type: 'hello'; sender: string; key?: string; seq?: number }
  | {
      type: 'clock';
      id: string;
      index: number;
      state: ClockState;
      sender: string;
      key?: string;
      seq?: number;
    };

/** One clock of a slide as the other window must show it (deck/channel/clock-sync.ts). */
export interface ClockState {
  t: number;
  playing: boolean;
  loop: boolean;
  speed: number;
  /**
   * While playing: the clock's phase (seconds into its cycle) at wall time `wall` (ms since the
   * epoch, performance.timeOrigin + performance.now()), from which both windows compute t.
   */
  anchor?: { phase: number; wall: number };
}

function clockState(v: unknown): ClockState | null {
  if (typeof v !== 'object' || v === null) return null;
  const c = v as Record<string, unknown>;
  const finite = (x: unknown): x is number => typeof x === 'number' && Number.isFinite(x);
  if (!finite(c.t) || !finite(c.speed) || typeof c.playing !== 'boolean' || typeof c.loop !== 'boolean')
    return null;
  const state: ClockState = {
    t: Math.min(1, Math.max(0, c.t)),
    playing: c.playing,
    loop: c.loop,
    speed: Math.min(8, Math.max(0.01, c.speed)),
  };
  const a = c.anchor as Record<string, unknown> | undefined;
  // A phase of at most an hour, a wall time after 2001: anything else is not a clock's.
  if (
    typeof a === 'object' &&
    a !== null &&
    finite(a.phase) &&
    finite(a.wall) &&
    a.phase >= 0 &&
    a.phase <= 3600 &&
    a.wall > 1e12
  )
    state.anchor = { phase: a.phase, wall: a.wall };
  return state;
}

/**
 * What a message is the latest of: its type, and for a clock which clock of which slide (a clock
 * message for the slide one window is leaving must not outrank one for the slide both end on).
 */
const kindOf = (m: SyncMessage): string => (m.type === 'clock' ? `clock:${m.id}:${m.index}` : m.type);

/** A whole number in [0, below): a reveal step, a clock's index. */
const isIndex = (v: unknown, below: number): v is number =>
  typeof v === 'number' && Number.isInteger(v) && v >= 0 && v < below;

const CHANNEL = 'keyframing-deck';
/** A pairing key: 22 to 64 URL-safe characters (the deck makes 128 random bits, 22 characters). */
const KEY_RE = /^[A-Za-z0-9_-]{22,64}$/;
/** The opener keeps its key for the tab's life, so a reload stays paired with its speaker view. */
const STORE = 'keyframing-pair';

export function parseSyncMessage(data: unknown): SyncMessage | null {
  if (typeof data !== 'object' || data === null) return null;
  const d = data as Record<string, unknown>;
  if (typeof d.sender !== 'string' || d.sender.length > 64) return null;
  const extra: { key?: string; seq?: number } = {};
  if (typeof d.key === 'string' && KEY_RE.test(d.key)) extra.key = d.key;
  if (typeof d.seq === 'number' && Number.isSafeInteger(d.seq) && d.seq >= 0) extra.seq = d.seq;
  const idOk = typeof d.id === 'string' && SLIDE_ID.test(d.id);
  if (d.type === 'slide' && idOk && isIndex(d.step, 100))
    return { type: 'slide', id: d.id as string, step: d.step, sender: d.sender, ...extra };
  if (d.type === 'params' && idOk && typeof d.values === 'object' && d.values !== null)
    return { type: 'params', id: d.id as string, values: d.values, sender: d.sender, ...extra };
  if (d.type === 'hello') return { type: 'hello', sender: d.sender, ...extra };
  if (d.type === 'clock' && idOk && isIndex(d.index, 16)) {
    const state = clockState(d.state);
    if (state)
      return { type: 'clock', id: d.id as string, index: d.index, state, sender: d.sender, ...extra };
  }
  return null;
}

/** The `pair=<key>` word of a page's query (the speaker view's URL), or null. */
export function pairKeyFromSearch(search: string): string | null {
  for (const w of search.replace(/^\?/, '').split('&')) {
    const eq = w.indexOf('=');
    if (eq > 0 && w.slice(0, eq) === 'pair' && KEY_RE.test(w.slice(eq + 1))) return w.slice(eq + 1);
  }
  return null;
}

/** 128 random bits as 22 URL-safe characters. */
export function newPairKey(): string {
  const bytes = crypto.getRandomValues(new Uint8Array(16));
  return btoa(String.fromCharCode(...bytes))
    .replace(/\+/g, '-')
    .replace(/\//g, '_')
    .replace(/=+$/, '');
}

/** The key this tab handed to its speaker view before a reload, or null. */
export function storedPairKey(): string | null {
  try {
    const k = window.sessionStorage.getItem(STORE);
    return k && KEY_RE.test(k) ? k : null;
  } catch {
    return null;
  }
}

export function storePairKey(key: string): void {
  try {
    window.sessionStorage.setItem(STORE, key);
  } catch {
    /* no storage (a sandbox): the pair lasts until this window reloads */
  }
}

/** (seq, sender) of a message: later when seq is larger, a tie broken by the sender's name. */
interface Stamp {
  seq: number;
  sender: string;
}
const later = (a: Stamp, b: Stamp): boolean => a.seq > b.seq || (a.seq === b.seq && a.sender > b.sender);

export interface SyncOptions {
  /** The pair's key; null: this window pairs with nobody (no channel is opened). */
  key: string | null;
  /** When to hand on what arrived (tests pass their own): once per animation frame by default. */
  schedule?: (run: () => void) => void;
  /**
   * Whether this deck has the slide a message names: a message naming another is dropped as it
   * arrives (it neither moves the window to slide 1 nor displaces a valid message in the inbox).
   */
  knows?: (id: string) => boolean;
}

/**
 * One side of the pair. `onMessage` is called at most once per kind per frame with the latest
 * message of that kind; it returns `false` to keep a message for the next frame (the slide it
 * names is still being mounted), unless a newer one replaces it meanwhile.
 */
export class Sync {
  private channel: BroadcastChannel | null = null;
  readonly sender = Math.random().toString(36).slice(2, 10);
  private key: string | null = null;
  /** The Lamport clock: above every seq this window has sent or seen. */
  private clock = 0;
  /** Per kind of message, the stamp of the last one written here or applied here. */
  private readonly stamps = new Map<string, Stamp>();
  /** What arrived since the last frame, the latest per kind, in the order kinds first arrived. */
  private readonly inbox = new Map<string, SyncMessage>();
  private scheduled = false;
  private readonly schedule: (run: () => void) => void;
  private readonly knows: (id: string) => boolean;

  constructor(
    private readonly onMessage: (m: SyncMessage) => boolean | void,
    opts: SyncOptions = { key: null },
  ) {
    this.schedule =
      opts.schedule ??
      ((run) =>
        typeof requestAnimationFrame === 'function'
          ? requestAnimationFrame(() => run())
          : setTimeout(run, 16));
    this.knows = opts.knows ?? (() => true);
    if (opts.key) this.pair(opts.key);
  }

  /** Whether this window has a partner's channel open. */
  get paired(): boolean {
    return this.channel !== null;
  }

  /** Join the pair with `key` (the audience window, when it opens the speaker view). */
  pair(key: string): void {
    if (this.key === key && this.channel) return;
    this.channel?.close();
    this.channel = null;
    this.key = KEY_RE.test(key) ? key : null;
    if (!this.key) return;
    try {
      this.channel =
        typeof BroadcastChannel === 'function' ? new BroadcastChannel(`${CHANNEL}/${this.key}`) : null;
    } catch {
      this.channel = null; // opaque origins (sandboxed frames) may refuse it: no mirroring there
    }
    this.channel?.addEventListener('message', (e: MessageEvent) => this.receive(e.data));
  }

  private receive(data: unknown): void {
    const m = parseSyncMessage(data);
    if (!m || m.sender === this.sender || m.key !== this.key || m.seq === undefined) return;
    if ('id' in m && !this.knows(m.id)) return;
    this.clock = Math.max(this.clock, m.seq);
    const kind = kindOf(m);
    if (
      m.type !== 'hello' &&
      !later({ seq: m.seq, sender: m.sender }, this.stamps.get(kind) ?? { seq: -1, sender: '' })
    )
      return;
    this.inbox.delete(kind); // re-inserted last: kinds are handed on in the order they last arrived
    this.inbox.set(kind, m);
    if (!this.scheduled) {
      this.scheduled = true;
      this.schedule(this.deliver);
    }
  }

  private readonly deliver = (): void => {
    this.scheduled = false;
    const due = [...this.inbox.values()];
    this.inbox.clear();
    for (const m of due) {
      // A change made here after the message arrived is later than it: the message lost.
      const kind = kindOf(m);
      if (
        m.type !== 'hello' &&
        !later({ seq: m.seq!, sender: m.sender }, this.stamps.get(kind) ?? { seq: -1, sender: '' })
      )
        continue;
      const before = this.stamps.get(kind);
      if (m.type !== 'hello') this.stamps.set(kind, { seq: m.seq!, sender: m.sender });
      let done: boolean | void = true;
      try {
        done = this.onMessage(m);
      } finally {
        // Not applied yet (its slide is still being mounted): kept for the next frame, unless a
        // newer one arrived meanwhile or a change here made it stale.
        if (done === false && this.stamps.get(kind)?.seq === m.seq) {
          if (before) this.stamps.set(kind, before);
          else this.stamps.delete(kind);
          if (!this.inbox.has(kind)) this.inbox.set(kind, m);
        }
      }
    }
    if (this.inbox.size && !this.scheduled) {
      this.scheduled = true;
      this.schedule(this.deliver);
    }
  };

  slide(id: string, step: number): void {
    this.flush(); // values due for the slide being left go first: the other window is still on it
    this.post({ type: 'slide', id, step, sender: this.sender });
  }

  /**
   * A drag changes the values in every frame: only the last values are posted, from a task of
   * their own after the current one (when the change came in an animation frame, after that
   * frame's paint), so the copy for the other window is not made inside the frame it delays.
   * The change is stamped now, so a message from the other window that arrives meanwhile loses.
   */
  params<S extends ParamSpec>(id: string, values: ParamValues<S>): void {
    if (!this.channel) return;
    const due = !this.due;
    this.due = this.stamped({ type: 'params', id, values, sender: this.sender });
    if (due) setTimeout(this.flush, 0);
  }

  private due: SyncMessage | null = null;

  private readonly flush = (): void => {
    const m = this.due;
    this.due = null;
    if (m) this.send(m);
  };

  /** A clock was played, paused, scrubbed, looped or sped up: the other window follows within a frame. */
  sendClock(id: string, index: number, state: ClockState): void {
    this.post({ type: 'clock', id, index, state, sender: this.sender });
  }

  /** Ask the other window for its slide and values (a window that joins the pair). */
  hello(): void {
    this.post({ type: 'hello', sender: this.sender });
  }

  /** Stop mirroring (values still due are dropped). */
  close(): void {
    this.due = null;
    this.inbox.clear();
    this.channel?.close();
    this.channel = null;
  }

  /** Give a message of ours its key and the next clock tick, and make it the latest of its kind. */
  private stamped<M extends SyncMessage>(m: M): M {
    const seq = ++this.clock;
    const kind = kindOf(m);
    if (m.type !== 'hello') this.stamps.set(kind, { seq, sender: this.sender });
    this.inbox.delete(kind); // what arrived before our own change is older than it
    return { ...m, key: this.key ?? undefined, seq };
  }

  private post(m: SyncMessage): void {
    if (!this.channel) return;
    this.send(this.stamped(m));
  }

  private send(m: SyncMessage): void {
    try {
      this.channel?.postMessage(m);
    } catch {
      /* a closed channel: nothing to mirror to */
    }
  }
}
