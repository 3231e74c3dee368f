import { afterEach, describe, expect, it } from 'vitest';
import {
  newPairKey,
  pairKeyFromSearch,
  parseSyncMessage,
  Sync,
  type SyncMessage,
} from '../../../src/deck/channel/sync';

// Node has BroadcastChannel: Syncs in one process talk as windows of one origin do. Each window's
// animation frames are a queue the test runs by hand (`frame()`), so nothing here is timed.
const open: Sync[] = [];
interface Win {
  sync: Sync;
  heard: SyncMessage[];
  frame(): void;
  frames: number;
}
function win(key: string | null, onMessage?: (m: SyncMessage) => boolean | void): Win {
  const queue: (() => void)[] = [];
  const heard: SyncMessage[] = [];
  const w: Win = {
    sync: new Sync(
      (m) => {
        heard.push(m);
        return onMessage?.(m);
      },
      { key, schedule: (run) => void queue.push(run) },
    ),
    heard,
    frames: 0,
    frame() {
      w.frames++;
      for (const run of queue.splice(0)) run();
    },
  };
  open.push(w.sync);
  return w;
}
/** Let the channel's messages arrive (they are delivered as tasks). */
const settle = (ms = 20): Promise<void> => new Promise((r) => setTimeout(r, ms));
/**
 * Wait until `n` messages have gone over the pair's channel (a tap on it counts them), then a
 * little more for the windows' own listeners: no fixed wait that a loaded machine outruns.
 */
async function posted(key: string, n: number, send: () => void): Promise<void> {
  const tap = new BroadcastChannel(`keyframing-deck/${key}`);
  let seen = 0;
  tap.onmessage = () => void seen++;
  send();
  for (let i = 0; i < 500 && seen < n; i++) await settle(10);
  tap.close();
  await settle(20);
}
afterEach(() => {
  for (const s of open.splice(0)) s.close();
});

describe('Sync: who pairs', () => {
  it('windows with the same key hear each other; others, and windows without a key, hear nothing', async () => {
    const key = newPairKey();
    const a = win(key);
    const b = win(key);
    const stranger = win(newPairKey());
    const embed = win(null);
    expect(embed.sync.paired).toBe(false);
    await posted(key, 1, () => {
      a.sync.slide('hermite', 1);
      embed.sync.slide('bezier', 0);
      stranger.sync.slide('title', 0);
    });
    for (const w of [a, b, stranger, embed]) w.frame();
    expect(b.heard).toMatchObject([{ type: 'slide', id: 'hermite', step: 1, key }]);
    expect(a.heard).toEqual([]);
    expect(stranger.heard).toEqual([]);
    expect(embed.heard).toEqual([]);
  });

  it("a message on the pair's channel without the key, or with another one, is ignored", async () => {
    const key = newPairKey();
    const b = win(key);
    const forger = new BroadcastChannel(`keyframing-deck/${key}`);
    forger.postMessage({ type: 'slide', id: 'title', step: 0, sender: 'x', seq: 99 });
    forger.postMessage({ type: 'slide', id: 'title', step: 0, sender: 'x', seq: 99, key: newPairKey() });
    forger.postMessage({ type: 'slide', id: 'title', step: 0, sender: 'x', key }); // no seq
    await settle();
    b.frame();
    forger.close();
    expect(b.heard).toEqual([]);
  });

  it('an old, unkeyed message on the old channel name reaches nobody', async () => {
    const b = win(newPairKey());
    const old = new BroadcastChannel('keyframing-deck');
    old.postMessage({ type: 'slide', id: 'title', step: 0, sender: 'x' });
    await settle();
    b.frame();
    old.close();
    expect(b.heard).toEqual([]);
  });

  it("pair keys: 128 random bits, read back from the speaker view's query only when well formed", () => {
    const k = newPairKey();
    expect(k).toMatch(/^[A-Za-z0-9_-]{22}$/);
    expect(newPairKey()).not.toBe(k);
    expect(pairKeyFromSearch(`?speaker&pair=${k}`)).toBe(k);
    expect(pairKeyFromSearch(`?pair=${k}&speaker&lang=en`)).toBe(k);
    expect(pairKeyFromSearch('?speaker')).toBeNull();
    expect(pairKeyFromSearch('?speaker&pair=short')).toBeNull();
    expect(pairKeyFromSearch(`?speaker&pair=${k}<script>`)).toBeNull();
    expect(pairKeyFromSearch(`?xpair=${k}`)).toBeNull();
  });
});

describe('Sync: floods and frames', () => {
  it('2000 slide messages in one frame are handed on once, the latest', async () => {
    const key = newPairKey();
    const a = win(key);
    const b = win(key);
    await posted(key, 2000, () => {
      for (let i = 0; i < 2000; i++) a.sync.slide(i % 2 ? 'hermite' : 'bezier', i % 3);
    });
    b.frame();
    expect(b.heard).toHaveLength(1);
    expect(b.heard[0]).toMatchObject({ type: 'slide', id: 'hermite', step: 1999 % 3 });
    b.frame();
    expect(b.heard).toHaveLength(1);
  });

  it('a frame hands on at most one message per kind: slide and values both, the slide first', async () => {
    const key = newPairKey();
    const a = win(key);
    const b = win(key);
    await posted(key, 2, () => {
      a.sync.slide('hermite', 0);
      for (let i = 0; i < 50; i++) a.sync.params('hermite', { x: i });
    });
    b.frame();
    expect(b.heard.map((m) => m.type)).toEqual(['slide', 'params']);
    expect(b.heard[1]).toMatchObject({ id: 'hermite', values: { x: 49 } });
  });

  it('posts the values of a drag once per task, the last ones', async () => {
    const key = newPairKey();
    const a = win(key);
    const b = win(key);
    await posted(key, 1, () => {
      for (let i = 0; i < 5; i++) a.sync.params('hermite', { x: i });
    });
    b.frame();
    expect(b.heard).toEqual([
      {
        type: 'params',
        id: 'hermite',
        values: { x: 4 },
        sender: a.sync.sender,
        key,
        seq: expect.any(Number),
      },
    ]);
  });

  it('sends the values due for a slide before saying the slide changed', async () => {
    const key = newPairKey();
    const a = win(key);
    const heardRaw: unknown[] = [];
    const tap = new BroadcastChannel(`keyframing-deck/${key}`);
    tap.onmessage = (e) => heardRaw.push(e.data);
    a.sync.params('hermite', { x: 1 });
    a.sync.slide('bezier', 0);
    await settle();
    tap.close();
    expect(heardRaw.map((m) => (m as SyncMessage).type)).toEqual(['params', 'slide']);
  });

  it('a message kept for later (its slide still mounting) is offered again next frame, unless a newer one came', async () => {
    const key = newPairKey();
    const a = win(key);
    let ready = false;
    const b = win(key, (m) => (m.type === 'params' ? ready : true));
    await posted(key, 1, () => a.sync.params('hermite', { x: 1 }));
    b.frame();
    b.frame();
    ready = true;
    b.frame();
    expect(b.heard.map((m) => (m as { values: unknown }).values)).toEqual([{ x: 1 }, { x: 1 }, { x: 1 }]);
    b.frame();
    expect(b.heard).toHaveLength(3);
  });

  it('does not hear itself', async () => {
    const key = newPairKey();
    const s = win(key);
    s.sync.hello();
    s.sync.slide('title', 0);
    await settle();
    s.frame();
    expect(s.heard).toEqual([]);
  });
});

describe('Sync: order', () => {
  /** Two windows that apply what they hear, as the deck does, without echoing it. */
  function deckPair(): { a: Win & { slide: string }; b: Win & { slide: string }; key: string } {
    const key = newPairKey();
    const a = Object.assign(
      win(key, (m) => void (m.type === 'slide' && (a.slide = m.id))),
      { slide: 'hermite' },
    );
    const b = Object.assign(
      win(key, (m) => void (m.type === 'slide' && (b.slide = m.id))),
      { slide: 'hermite' },
    );
    return { a, b, key };
  }

  it('→ in one window and ← in the other at the same moment: both end on the same slide', async () => {
    for (let run = 0; run < 20; run++) {
      const { a, b, key } = deckPair();
      await posted(key, 2, () => {
        a.slide = 'bezier';
        a.sync.slide('bezier', 0); // →
        b.slide = 'lagrange';
        b.sync.slide('lagrange', 0); // ←
      });
      a.frame();
      b.frame();
      expect(a.slide).toBe(b.slide);
      a.sync.close();
      b.sync.close();
    }
  });

  it('a change made here after a message arrived, before its frame, wins over it', async () => {
    const { a, b } = deckPair();
    a.sync.slide('bezier', 0);
    await settle();
    b.slide = 'catmull-rom';
    b.sync.slide('catmull-rom', 0);
    b.frame();
    expect(b.slide).toBe('catmull-rom');
    await settle();
    a.frame();
    expect(a.slide).toBe('catmull-rom');
  });

  it('seeded interleavings of presses in both windows always converge', async () => {
    const ids = ['title', 'hermite', 'bezier', 'catmull-rom'];
    let seed = 15;
    const rand = (n: number): number => ((seed = (seed * 1103515245 + 12345) % 2 ** 31), seed % n);
    for (let run = 0; run < 30; run++) {
      const { a, b } = deckPair();
      for (let k = 0; k < 12; k++) {
        const w = rand(2) ? a : b;
        const id = ids[rand(ids.length)]!;
        w.slide = id;
        w.sync.slide(id, 0);
        if (rand(3) === 0) await settle();
        if (rand(2)) a.frame();
        if (rand(2)) b.frame();
      }
      await settle(100);
      a.frame();
      b.frame();
      expect(a.slide).toBe(b.slide);
      a.sync.close();
      b.sync.close();
    }
  }, 60_000);
});

describe('parseSyncMessage', () => {
  it('keeps well-formed messages and refuses the rest', () => {
    expect(parseSyncMessage({ type: 'slide', id: 'title', step: 2, sender: 'a' })).toEqual({
      type: 'slide',
      id: 'title',
      step: 2,
      sender: 'a',
    });
    expect(parseSyncMessage({ type: 'slide', id: 'Title!', step: 2, sender: 'a' })).toBeNull();
    expect(parseSyncMessage({ type: 'slide', id: 'title', step: 1.5, sender: 'a' })).toBeNull();
    expect(parseSyncMessage({ type: 'params', id: 'title', values: null, sender: 'a' })).toBeNull();
    expect(parseSyncMessage({ type: 'hello', sender: 'x'.repeat(65) })).toBeNull();
    expect(parseSyncMessage('hello')).toBeNull();
  });

  it('keeps a well-formed key and sequence number, and drops malformed ones', () => {
    const key = newPairKey();
    expect(parseSyncMessage({ type: 'hello', sender: 'a', key, seq: 3 })).toEqual({
      type: 'hello',
      sender: 'a',
      key,
      seq: 3,
    });
    expect(parseSyncMessage({ type: 'hello', sender: 'a', key: 'x', seq: -1 })).toEqual({
      type: 'hello',
      sender: 'a',
    });
    expect(parseSyncMessage({ type: 'hello', sender: 'a', key: 7, seq: 1.5 })).toEqual({
      type: 'hello',
      sender: 'a',
    });
    expect(parseSyncMessage({ type: 'hello', sender: 'a', seq: 2 ** 60 })).toEqual({
      type: 'hello',
      sender: 'a',
    });
  });
});

describe('Sync: slides this deck does not have', () => {
  it('a message naming an unknown slide is dropped as it arrives and does not displace the valid one before it', async () => {
    const key = newPairKey();
    const a = win(key);
    const queue: (() => void)[] = [];
    const heard: SyncMessage[] = [];
    const b = new Sync((m) => void heard.push(m), {
      key,
      schedule: (run) => void queue.push(run),
      knows: (id) => id !== 'no-such-slide',
    });
    open.push(b);
    a.sync.slide('hermite', 0);
    a.sync.slide('no-such-slide', 0);
    a.sync.params('no-such-slide', { x: 1 });
    await settle();
    for (const run of queue.splice(0)) run();
    expect(heard).toMatchObject([{ type: 'slide', id: 'hermite' }]);
  });
});

describe('clock messages', () => {
  const state = { t: 0.85, playing: false, loop: true, speed: 0.5 };
  it("carry a clock's whole state, clamped into its ranges", () => {
    expect(parseSyncMessage({ type: 'clock', id: 'bezier', index: 0, state, sender: 'a' })).toEqual({
      type: 'clock',
      id: 'bezier',
      index: 0,
      state,
      sender: 'a',
    });
    expect(
      parseSyncMessage({
        type: 'clock',
        id: 'bezier',
        index: 1,
        state: { ...state, t: 7, speed: 100 },
        sender: 'a',
      }),
    ).toEqual({
      type: 'clock',
      id: 'bezier',
      index: 1,
      state: { ...state, t: 1, speed: 8 },
      sender: 'a',
    });
  });
  it("keep a playing clock's anchor (phase at a wall time) when it is well formed, and drop it otherwise", () => {
    const playing = { ...state, playing: true, anchor: { phase: 1.25, wall: 1_797_000_000_000.5 } };
    expect(
      parseSyncMessage({ type: 'clock', id: 'bezier', index: 0, state: playing, sender: 'a' }),
    ).toMatchObject({ state: playing });
    for (const anchor of [
      { phase: -1, wall: 1_797_000_000_000 },
      { phase: 1, wall: 5 },
      { phase: Infinity, wall: 1_797_000_000_000 },
      'soon',
      null,
    ]) {
      const m = parseSyncMessage({
        type: 'clock',
        id: 'bezier',
        index: 0,
        state: { ...state, anchor },
        sender: 'a',
      });
      expect(m).toEqual({ type: 'clock', id: 'bezier', index: 0, state, sender: 'a' });
    }
  });
  it('refuse a bad index, a missing field or a number that is not finite', () => {
    expect(parseSyncMessage({ type: 'clock', id: 'bezier', index: 16, state, sender: 'a' })).toBeNull();
    expect(parseSyncMessage({ type: 'clock', id: 'bezier', index: 0.5, state, sender: 'a' })).toBeNull();
    expect(
      parseSyncMessage({ type: 'clock', id: 'bezier', index: 0, state: { ...state, t: NaN }, sender: 'a' }),
    ).toBeNull();
    expect(
      parseSyncMessage({
        type: 'clock',
        id: 'bezier',
        index: 0,
        state: { t: 0.5, playing: 'yes', loop: true, speed: 1 },
        sender: 'a',
      }),
    ).toBeNull();
    expect(parseSyncMessage({ type: 'clock', id: 'bezier', index: 0, sender: 'a' })).toBeNull();
  });
});
