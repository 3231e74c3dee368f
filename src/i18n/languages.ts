/**
 * The languages the deck speaks, and how a page picks one: `?lang=` in the page's query first
 * (`lang=zh-TW`, `lang=en`), else the first of the browser's languages the deck has, else English.
 * Pure functions of their arguments: the deck reads the address and `navigator.languages`.
 */

export interface Language {
  /** The code written in `?lang=` and in catalogue file names (`text.zh-TW.ts`). */
  readonly code: string;
  /** `<html lang>` while the page shows this language (BCP 47, with the script for Chinese). */
  readonly html: string;
  /** The locale `Intl` formats numbers with. */
  readonly intl: string;
  /** The language's name in itself, for the language switch. */
  readonly name: string;
  /** Other tags a browser may send for it (compared case-insensitively, as prefixes). */
  readonly aliases: readonly string[];
}

export const LANGUAGES = [
  { code: 'en', html: 'en', intl: 'en', name: 'English', aliases: ['en'] },
  {
    code: 'zh-TW',
    html: 'zh-Hant-TW',
    intl: 'zh-TW',
    name: '繁體中文',
    // Traditional Chinese wherever it is read; Simplified (zh-CN, zh-Hans, zh-SG) is another edition.
    aliases: ['zh-TW', 'zh-Hant', 'zh-HK', 'zh-MO'],
  },
] as const satisfies readonly Language[];

export type Lang = (typeof LANGUAGES)[number]['code'];

/** The source language: every catalogue is written in it first, and it fills any gap of another. */
export const SOURCE_LANG: Lang = 'en';

/** The query word that names the language (`?lang=zh-TW`). */
export const LANG_WORD = 'lang';

export function language(code: Lang): Language {
  return LANGUAGES.find((l) => l.code === code)!;
}

/** A tag (`zh-tw`, `zh_Hant_TW`, `EN-us`) → the deck's language it names, or null. */
export function matchLanguage(tag: string): Lang | null {
  if (typeof tag !== 'string' || tag.length > 35) return null;
  const t = tag.trim().replace(/_/g, '-').toLowerCase();
  if (t === '') return null;
  for (const l of LANGUAGES) {
    for (const a of l.aliases) {
      const x = a.toLowerCase();
      if (t === x || t.startsWith(`${x}-`)) return l.code;
    }
  }
  return null;
}

/** The value of `lang` in a query string (`?embed&lang=zh-TW`), or null if absent; never throws. */
export function langInQuery(search: string): string | null {
  if (typeof search !== 'string') return null;
  let found: string | null = null;
  for (const w of search.replace(/^\?/, '').split('&')) {
    const eq = w.indexOf('=');
    const key = eq < 0 ? w : w.slice(0, eq);
    if (key.toLowerCase() !== LANG_WORD || eq < 0) continue;
    try {
      found = decodeURIComponent(w.slice(eq + 1));
    } catch {
      /* a broken escape names no language */
    }
  }
  return found;
}

/**
 * The language a page shows: `?lang=` when it names one of ours (`asked`: the address chose it),
 * else the first of `preferred` (the browser's languages, in order) we have, else English.
 */
export function chooseLanguage(
  search: string,
  preferred: readonly string[] = [],
): { lang: Lang; asked: boolean } {
  const q = langInQuery(search);
  const fromQuery = q === null ? null : matchLanguage(q);
  if (fromQuery) return { lang: fromQuery, asked: true };
  for (const tag of preferred ?? []) {
    const m = matchLanguage(tag);
    if (m) return { lang: m, asked: false };
  }
  return { lang: SOURCE_LANG, asked: false };
}

/** `search` with `lang=<code>` set (replacing any `lang` word), other words kept in their order. */
export function withLang(search: string, code: Lang): string {
  const words = search
    .replace(/^\?/, '')
    .split('&')
    .filter((w) => w !== '' && (w.split('=')[0] ?? '').toLowerCase() !== LANG_WORD);
  words.push(`${LANG_WORD}=${encodeURIComponent(code)}`);
  return `?${words.join('&')}`;
}
