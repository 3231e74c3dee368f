import {
  chooseLanguage,
  currentLang,
  installAll,
  language,
  LANG_WORD,
  langInQuery,
  setLanguage,
  SOURCE_LANG,
  withLang,
  type Lang,
} from '../../i18n';
import text from '../text';

/**
 * The language of the page: `?lang=` first, else the browser's languages, else English (i18n's
 * chooseLanguage). Its catalogue is fetched before anything is built, as a chunk of its own: the
 * English page fetches nothing. `<html lang>` follows, and so does the page's title.
 */
const catalogues = import.meta.glob<Record<string, object>>('./catalogues/*.ts', { import: 'default' });

/** Choose, load and apply the page's language. Never rejects: a catalogue that fails to load leaves English. */
export async function startLanguage(
  loc: { search: string; href: string } = location,
  preferred: readonly string[] = navigator.languages ?? [navigator.language],
): Promise<Lang> {
  const { lang, asked } = chooseLanguage(loc.search, preferred);
  if (lang !== SOURCE_LANG) {
    const load = catalogues[`./catalogues/${lang}.ts`];
    try {
      const catalogue = load ? await load().catch(() => load()) : null; // a dropped chunk is asked for once more
      if (catalogue) {
        setLanguage(lang);
        installAll(catalogue);
      }
    } catch {
      /* offline without this chunk: the page shows English */
    }
    // Chosen by the browser: written into the address, so that every link the page makes (the
    // permalink, the embed code, the full lecture, the study view) keeps the language shown.
    if (!asked && currentLang() === lang)
      history.replaceState(history.state, '', withLangHref(loc.href, lang));
  }
  applyLanguage();
  return currentLang();
}

/** `<html lang>`, the title and the deck's label in the language shown. */
export function applyLanguage(): void {
  const html = document.documentElement;
  html.lang = language(currentLang()).html;
  if (currentLang() === SOURCE_LANG) return; // index.html's own words
  document.title = text.lectureTitle;
  document.getElementById('deck')?.setAttribute('aria-label', text.deckLabel);
}

/** `href` with `lang=<code>` in its query (before the hash), every other word kept. */
export function withLangHref(href: string, code: Lang): string {
  const hash = href.indexOf('#');
  const head = hash < 0 ? href : href.slice(0, hash);
  const tail = hash < 0 ? '' : href.slice(hash);
  const q = head.indexOf('?');
  const base = q < 0 ? head : head.slice(0, q);
  return base + withLang(q < 0 ? '' : head.slice(q), code) + tail;
}

/** The query words a page keeps for its language (`lang=zh-TW`), or '' when the address names none. */
export function langWord(search: string): string {
  const asked = langInQuery(search);
  return asked === null ? '' : `${LANG_WORD}=${encodeURIComponent(asked)}`;
}
