import { describe, expect, it } from 'vitest';
import { chooseLanguage, langInQuery, language, LANGUAGES, matchLanguage, withLang } from '../../src/i18n';

describe('languages', () => {
  it('names each language in itself, with its <html lang>', () => {
    expect(language('zh-TW').html).toBe('zh-Hant-TW');
    expect(language('en').html).toBe('en');
    expect(new Set(LANGUAGES.map((l) => l.code)).size).toBe(LANGUAGES.length);
  });

  it('matches tags case-insensitively, as prefixes, with _ for -', () => {
    expect(matchLanguage('zh-TW')).toBe('zh-TW');
    expect(matchLanguage('zh-tw')).toBe('zh-TW');
    expect(matchLanguage('zh_Hant_TW')).toBe('zh-TW');
    expect(matchLanguage('zh-Hant')).toBe('zh-TW');
    expect(matchLanguage('zh-HK')).toBe('zh-TW');
    expect(matchLanguage('en-GB')).toBe('en');
    expect(matchLanguage('EN')).toBe('en');
    // Simplified Chinese is another edition, and a prefix must end at a dash
    expect(matchLanguage('zh-CN')).toBeNull();
    expect(matchLanguage('zh')).toBeNull();
    expect(matchLanguage('zh-TWX')).toBeNull();
    expect(matchLanguage('eng')).toBeNull();
    expect(matchLanguage('')).toBeNull();
    expect(matchLanguage('x'.repeat(100))).toBeNull();
  });

  it('reads lang= from a query, safely, the last occurrence winning', () => {
    expect(langInQuery('?embed&lang=zh-TW')).toBe('zh-TW');
    expect(langInQuery('lang=en&LANG=zh-tw')).toBe('zh-tw');
    expect(langInQuery('?language=zh-TW')).toBeNull();
    expect(langInQuery('?lang')).toBeNull();
    expect(langInQuery('?lang=%E0%A4%A')).toBeNull();
    expect(langInQuery('')).toBeNull();
  });

  it('chooses ?lang= first, then the browser’s languages in order, then English', () => {
    expect(chooseLanguage('?lang=zh-TW', ['en-US'])).toEqual({ lang: 'zh-TW', asked: true });
    expect(chooseLanguage('?lang=en', ['zh-TW'])).toEqual({ lang: 'en', asked: true });
    expect(chooseLanguage('', ['zh-TW', 'en'])).toEqual({ lang: 'zh-TW', asked: false });
    expect(chooseLanguage('', ['fr-FR', 'zh-Hant-TW'])).toEqual({ lang: 'zh-TW', asked: false });
    expect(chooseLanguage('', ['zh-CN', 'en'])).toEqual({ lang: 'en', asked: false });
    expect(chooseLanguage('?lang=fr', ['zh-TW'])).toEqual({ lang: 'zh-TW', asked: false });
    expect(chooseLanguage('', [])).toEqual({ lang: 'en', asked: false });
  });

  it('sets lang= in a query, replacing any, keeping the other words in order', () => {
    expect(withLang('', 'zh-TW')).toBe('?lang=zh-TW');
    expect(withLang('?embed&lang=en&report=x', 'zh-TW')).toBe('?embed&report=x&lang=zh-TW');
    expect(withLang('?view=study', 'en')).toBe('?view=study&lang=en');
  });
});
