import { afterEach, describe, expect, it } from 'vitest';
import { parseSyncMessage, Sync, type SyncMessage } from '../../src/deck/sync';

// Node has BroadcastChannel: two Syncs in one process talk as two windows of one origin do.
const open: Sync[] = [];
const pair = (): { a: Sync; heard: SyncMessage[] } => {
  const heard: SyncMessage[] = [];
  const a = new Sync(() => undefined);
  const b = new Sync((m) => heard.push(m));
  open.push(a, b);
  return { a, heard };
};
const settle = (): Promise<void> => new Promise((r) => setTimeout(r, 30));
afterEach(() => {
  for (const s of open.splice(0)) s.close();
});

describe('Sync', () => {
  it('posts the values of a drag once per task, the last ones', async () => {
    const { a, heard } = pair();
    for (let i = 0; i < 5; i++) a.params('hermite', { x: i });
    await settle();
    expect(heard).toEqual([{ type: 'params', id: 'hermite', values: { x: 4 }, sender: a.sender }]);
  });

  it('sends the values due for a slide before saying the slide changed', async () => {
    const { a, heard } = pair();
    a.params('hermite', { x: 1 });
    a.slide('bezier', 0);
    await settle();
    expect(heard.map((m) => m.type)).toEqual(['params', 'slide']);
    expect(heard[0]).toMatchObject({ id: 'hermite', values: { x: 1 } });
  });

  it('does not hear itself', async () => {
    const heard: SyncMessage[] = [];
    const s = new Sync((m) => heard.push(m));
    open.push(s);
    s.hello();
    await settle();
    expect(heard).toEqual([]);
  });
});

describe('parseSyncMessage', () => {
  it('keeps well-formed messages and refuses the rest', () => {
    expect(parseSyncMessage({ type: 'slide', id: 'title', step: 2, sender: 'a' })).toEqual({ type: 'slide', id: 'title', step: 2, sender: 'a' });
    expect(parseSyncMessage({ type: 'slide', id: 'Title!', step: 2, sender: 'a' })).toBeNull();
    expect(parseSyncMessage({ type: 'slide', id: 'title', step: 1.5, sender: 'a' })).toBeNull();
    expect(parseSyncMessage({ type: 'params', id: 'title', values: null, sender: 'a' })).toBeNull();
    expect(parseSyncMessage({ type: 'hello', sender: 'x'.repeat(65) })).toBeNull();
    expect(parseSyncMessage('hello')).toBeNull();
  });
});

describe('clock messages', () => {
  const state = { t: 0.85, playing: false, loop: true, speed: 0.5 };
  it('carry a clock\'s whole state, clamped into its ranges', () => {
    expect(parseSyncMessage({ type: 'clock', id: 'bezier', index: 0, state, sender: 'a' })).toEqual({ type: 'clock', id: 'bezier', index: 0, state, sender: 'a' });
    expect(parseSyncMessage({ type: 'clock', id: 'bezier', index: 1, state: { ...state, t: 7, speed: 100 }, sender: 'a' })).toEqual({
      type: 'clock',
      id: 'bezier',
      index: 1,
      state: { ...state, t: 1, speed: 8 },
      sender: 'a',
    });
  });
  it('refuse a bad index, a missing field or a number that is not finite', () => {
    expect(parseSyncMessage({ type: 'clock', id: 'bezier', index: 16, state, sender: 'a' })).toBeNull();
    expect(parseSyncMessage({ type: 'clock', id: 'bezier', index: 0.5, state, sender: 'a' })).toBeNull();
    expect(parseSyncMessage({ type: 'clock', id: 'bezier', index: 0, state: { ...state, t: NaN }, sender: 'a' })).toBeNull();
    expect(parseSyncMessage({ type: 'clock', id: 'bezier', index: 0, state: { t: 0.5, playing: 'yes', loop: true, speed: 1 }, sender: 'a' })).toBeNull();
    expect(parseSyncMessage({ type: 'clock', id: 'bezier', index: 0, sender: 'a' })).toBeNull();
  });
});
