import { afterEach, describe, expect, it } from 'vitest';
import {
  extraKeys,
  install,
  messages,
  missingKeys,
  num,
  percent,
  setLanguage,
  type Translation,
} from '../../src/i18n';

const en = messages('tests/i18n/sample', {
  title: 'Keyframing',
  frameOf: (frame: number, frames: number) => `${num(frame)} of ${num(frames)}`,
  bullets: ['one', 'two'],
  group: { play: 'Play', pause: 'Pause' },
});

const zh = {
  title: '關鍵影格',
  frameOf: (frame: number, frames: number) => `第 ${num(frame)} 格，共 ${num(frames)} 格`,
  bullets: ['一', '二'],
  group: { play: '播放' },
} satisfies Translation<typeof en>;

afterEach(() => setLanguage('en'));

describe('catalogues', () => {
  it('reads English until a language is set and its translation installed', () => {
    expect(en.title).toBe('Keyframing');
    expect(en.frameOf(3, 12)).toBe('3 of 12');
    install('tests/i18n/sample', zh); // ignored while English is shown
    expect(en.title).toBe('Keyframing');
  });

  it('reads the active language at the time of each read, nested groups included', () => {
    setLanguage('zh-TW');
    install('tests/i18n/sample', zh);
    expect(en.title).toBe('關鍵影格');
    expect(en.frameOf(3, 12)).toBe('第 3 格，共 12 格');
    expect(en.bullets).toEqual(['一', '二']);
    expect(en.group.play).toBe('播放');
    setLanguage('en');
    expect(en.title).toBe('Keyframing');
  });

  it('falls back to English for a missing key, never to the key', () => {
    setLanguage('zh-TW');
    install('tests/i18n/sample', zh);
    expect(en.group.pause).toBe('Pause');
  });

  it('falls back to English for a value of the wrong shape', () => {
    setLanguage('zh-TW');
    install('tests/i18n/sample', { title: 42, bullets: ['只有一個'], frameOf: 'no' });
    expect(en.title).toBe('Keyframing');
    expect(en.bullets).toEqual(['one', 'two']);
    expect(en.frameOf(1, 2)).toBe('1 of 2');
  });

  it('lists missing and extra keys as dotted paths', () => {
    expect(missingKeys(en, zh)).toEqual(['group.pause']);
    expect(missingKeys(en, {})).toEqual(['title', 'frameOf', 'bullets', 'group.play', 'group.pause']);
    expect(missingKeys(en, { ...zh, bullets: ['一'] })).toEqual(['bullets', 'group.pause']);
    expect(extraKeys(en, { ...zh, old: 'x', group: { play: '播放', stop: '停' } })).toEqual([
      'group.stop',
      'old',
    ]);
  });

  it('is read-only and refuses a second declaration of a namespace', () => {
    expect(() => {
      (en as { title: string }).title = 'x';
    }).toThrow(TypeError);
    expect(() => messages('tests/i18n/sample', { title: 'other' })).toThrow(/declared twice/);
  });

  it('rejects at compile time a key English lacks or a message of another shape', () => {
    // @ts-expect-error: not a key of the English catalogue
    const extra: Translation<typeof en> = { titel: 'x' };
    // @ts-expect-error: English has a function of two numbers here
    const shape: Translation<typeof en> = { frameOf: 'x' };
    expect([extra, shape]).toHaveLength(2);
  });
});

describe('numbers in prose', () => {
  it('formats by Intl for the language: fixed decimals, grouping from five digits', () => {
    expect(num(0.5, 2)).toBe('0.50');
    expect(num(1024)).toBe('1024');
    expect(num(12345)).toBe('12,345');
    expect(num(1234, 0, { group: true })).toBe('1,234');
    expect(num(-0.25, 2, { minus: true })).toBe('\u22120.25');
    expect(num(Number.NaN)).toBe('–');
    expect(percent(0.013, 1)).toBe('1.3%');
    setLanguage('zh-TW');
    expect(num(12345.678, 1)).toBe('12,345.7');
    expect(percent(0.25)).toBe('25%');
  });
});
