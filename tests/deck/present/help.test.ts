import { describe, expect, it } from 'vitest';
import { helpRows, REVEAL_KEYS_OFF } from '../../../src/deck/present/help';
import { DECK_KEYS } from '../../../src/deck/present/keyboard';

/** The single keys a row names ("→ , ↓ , Space" → ['→', '↓', 'Space']). */
const keysOf = (row: string): string[] =>
  row
    .split(/\s+,\s+/)
    .map((k) => k.trim())
    .filter(Boolean);

describe('help', () => {
  it('gives every key one meaning: no key in two rows', () => {
    for (const mode of ['deck', 'speaker', 'embed'] as const) {
      const seen = new Map<string, string>();
      for (const [keys, meaning] of helpRows(mode))
        for (const k of keysOf(keys)) {
          expect(seen.get(k), `${k} in "${meaning}" and "${seen.get(k)}"`).toBeUndefined();
          seen.set(k, meaning);
        }
    }
  });

  it("lists the deck's own keys and S, and none of the aliases turned off", () => {
    const listed = helpRows('deck').flatMap(([k]) => keysOf(k));
    for (const k of DECK_KEYS) expect(listed.join(' ')).toContain(k.key);
    expect(listed).toContain('S');
    expect(listed).not.toContain('H');
    expect(listed).not.toContain('V');
    expect(Object.keys(REVEAL_KEYS_OFF).map(Number)).toEqual(expect.arrayContaining([72, 86]));
    // J, K, L are ours (bound before reveal's aliases), never off.
    for (const code of [74, 75, 76]) expect(REVEAL_KEYS_OFF[code]).toBeUndefined();
  });

  it('lists S only where it opens the speaker view', () => {
    expect(helpRows('speaker').some(([k]) => k === 'S')).toBe(false);
    expect(helpRows('embed').some(([k]) => k === 'S')).toBe(false);
  });

  it('lists, in an embed, only what one slide has: its steps, the demo keys, the help', () => {
    const rows = helpRows('embed');
    const listed = rows.flatMap(([k]) => keysOf(k));
    for (const k of DECK_KEYS) expect(listed.join(' ')).toContain(k.key);
    expect(listed).toEqual(expect.arrayContaining(['→', '←', 'Space', 'PageDown', 'PageUp', '?', 'Esc']));
    // no other slide, overview, fullscreen, black screen or jump in a frame of one slide
    for (const k of ['Home', 'End', 'G', 'O', 'B', 'S', 'Alt+←']) expect(listed).not.toContain(k);
    expect(rows.some(([, meaning]) => /slide$/.test(meaning) && !/this slide/.test(meaning))).toBe(false);
  });
});
