/**
 * The deck's languages: the catalogues (every user-facing string, English the source), the active
 * language, and numbers in prose. Every layer may import this folder; it imports nothing of theirs.
 * How to add a language or a string: docs/translating.md.
 */
export {
  currentLang,
  currentLocale,
  extraKeys,
  install,
  installAll,
  installed,
  messages,
  missingKeys,
  namespaces,
  setLanguage,
  sourceOf,
  type Message,
  type MessageFn,
  type MessageGroup,
  type Translation,
} from './catalogue';
export { list, num, percent } from './format';
export {
  LANGUAGES,
  LANG_WORD,
  SOURCE_LANG,
  chooseLanguage,
  langInQuery,
  language,
  matchLanguage,
  withLang,
  type Lang,
  type Language,
} from './languages';
