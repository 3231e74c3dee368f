import { describe, expect, it } from 'vitest';
import { extraKeys, LANGUAGES, missingKeys, SOURCE_LANG, type MessageGroup } from '../../src/i18n';

/**
 * Every English catalogue (`src/**\/text.ts`, `src/**\/demo-text.ts`) against its translation in each
 * language (`text.<lang>.ts` beside it): the test fails listing, per language, each catalogue's
 * missing keys (a translator's to-do list) and the keys English no longer has.
 */
const english = import.meta.glob<MessageGroup>(['/src/**/text.ts', '/src/**/demo-text.ts'], {
  eager: true,
  import: 'default',
});
const translations = import.meta.glob<object>(['/src/**/text.*.ts', '/src/**/demo-text.*.ts'], {
  eager: true,
  import: 'default',
});
const sources = import.meta.glob<string>(['/src/**/text.ts', '/src/**/demo-text.ts'], {
  eager: true,
  query: '?raw',
  import: 'default',
});

/** `/src/slides/keyframing/text.ts` → `slides/keyframing/text` */
const nsOf = (path: string): string => path.replace(/^\/src\//, '').replace(/\.ts$/, '');
const others = LANGUAGES.filter((l) => l.code !== SOURCE_LANG);

describe('catalogues', () => {
  it('finds the catalogues: every slide has its title and notes, and its demo words', () => {
    const ns = Object.keys(english).map(nsOf);
    expect(ns.filter((n) => /^slides\/[a-z0-9-]+\/text$/.test(n)).length).toBeGreaterThanOrEqual(42);
    expect(ns.filter((n) => /^slides\/[a-z0-9-]+\/demo-text$/.test(n)).length).toBeGreaterThanOrEqual(42);
    for (const n of ['deck/text', 'deck/study/text', 'slides/kit/text', 'scene/text'])
      expect(ns).toContain(n);
  });

  it('declares each English catalogue under its own path', () => {
    const wrong = Object.entries(sources)
      .filter(([path, src]) => !src.includes(`messages('${nsOf(path)}'`))
      .map(([path]) => path);
    expect(wrong, "English catalogues whose messages('…') namespace is not their path").toEqual([]);
  });

  for (const lang of others) {
    it(`${lang.code}: no key is missing`, () => {
      const missing: string[] = [];
      for (const [path, en] of Object.entries(english)) {
        const tr = translations[path.replace(/\.ts$/, `.${lang.code}.ts`)];
        const keys = missingKeys(en, tr);
        if (keys.length) missing.push(`${nsOf(path)}: ${keys.join(', ')}`);
      }
      expect(missing, `${lang.code} lacks these keys (catalogue: keys)`).toEqual([]);
    });

    it(`${lang.code}: no key English does not have`, () => {
      const extra: string[] = [];
      for (const [path, tr] of Object.entries(translations)) {
        if (!path.endsWith(`.${lang.code}.ts`)) continue;
        const en = english[path.replace(`.${lang.code}.ts`, '.ts')];
        if (!en) extra.push(`${path}: no English catalogue beside it`);
        else {
          const keys = extraKeys(en, tr);
          if (keys.length) extra.push(`${path}: ${keys.join(', ')}`);
        }
      }
      expect(extra).toEqual([]);
    });
  }
});
