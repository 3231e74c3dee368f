import { SOURCE_LANG, language, type Lang } from './languages';

/**
 * The catalogues: every user-facing string of the deck, English the source. A catalogue is a plain
 * object written beside the code that shows it (`src/slides/<id>/text.ts`, `src/deck/text.ts`, …):
 *
 *   export default messages('slides/keyframing/demo-text', {
 *     frame: 'Frame',
 *     frameOf: (frame: number, frames: number) => `${num(frame)} of ${num(frames)}`,
 *   });
 *
 * Its values are strings, lists of strings, functions of numbers or strings returning a string
 * (never a sentence built by concatenating pieces: the whole sentence is one message, so a
 * language can put the number where its grammar wants it), or nested groups of these.
 *
 * A translation is a file beside it with the language's code (`demo-text.zh-TW.ts`), typed against
 * the English (`satisfies Translation<typeof en>`): a key English does not have, a string where
 * English has a function, or a function of other arguments fails to compile. A key it lacks shows
 * in English at run time (never as a raw key), and `missingKeys` lists it (tests/i18n).
 *
 * `messages()` returns a view of the English object that reads the active language's translation
 * first, at the time of each read: a catalogue can be imported before the language is loaded.
 */

export type MessageFn = (...args: never[]) => string;
export type Message = string | readonly string[] | MessageFn | MessageGroup;
export interface MessageGroup {
  readonly [key: string]: Message;
}

/** What a language supplies for an English catalogue `T`: the same keys (any may be missing), the same shapes. */
export type Translation<T> = {
  readonly [K in keyof T]?: T[K] extends (...args: infer A) => string
    ? (...args: A) => string
    : T[K] extends string
      ? string
      : T[K] extends readonly string[]
        ? readonly string[]
        : Translation<T[K]>;
};

/** Every English catalogue created, by namespace (its file's path under src/, without `.ts`). */
const sources = new Map<string, MessageGroup>();
/** The active language's translations, by namespace. */
const tables = new Map<string, MessageGroup>();
let active: Lang = SOURCE_LANG;

/** The language the page shows. */
export function currentLang(): Lang {
  return active;
}

/** The `Intl` locale of the language shown. */
export function currentLocale(): string {
  return language(active).intl;
}

/**
 * Make `code` the language shown (the deck does this once, before it builds anything). Switching
 * forgets the translations installed for the previous language.
 */
export function setLanguage(code: Lang): void {
  if (code === active) return;
  active = code;
  tables.clear();
}

/** Install a translation of namespace `ns` for the active language (the deck's loader calls this). */
export function install(ns: string, translation: object): void {
  if (active === SOURCE_LANG) return;
  tables.set(ns, translation as MessageGroup);
}

/** Install every entry of a language's catalogue: namespace → translation. */
export function installAll(catalogue: Readonly<Record<string, object>>): void {
  for (const [ns, tr] of Object.entries(catalogue)) install(ns, tr);
}

/** Whether a translation of `ns` is installed for the active language. */
export function installed(ns: string): boolean {
  return tables.has(ns);
}

function isGroup(v: unknown): v is MessageGroup {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

/** A translated value is used only if it has the English value's shape; anything else reads as English. */
function fits(en: unknown, tr: unknown): boolean {
  if (tr === undefined || tr === null) return false;
  if (typeof en === 'string') return typeof tr === 'string';
  if (typeof en === 'function') return typeof tr === 'function';
  if (Array.isArray(en))
    return Array.isArray(tr) && tr.length === en.length && tr.every((s) => typeof s === 'string');
  return false;
}

const views = new WeakMap<object, Map<string, object>>();

function view<T extends MessageGroup>(en: T, ns: string, path: readonly string[]): T {
  return new Proxy(en, {
    get(target, key, receiver) {
      const base: unknown = Reflect.get(target, key, receiver);
      if (typeof key !== 'string') return base;
      if (isGroup(base)) {
        let byNs = views.get(base);
        if (!byNs) views.set(base, (byNs = new Map()));
        let sub = byNs.get(ns);
        if (!sub) byNs.set(ns, (sub = view(base, ns, [...path, key])));
        return sub;
      }
      let tr: unknown = tables.get(ns);
      for (const p of path) tr = isGroup(tr) ? tr[p] : undefined;
      const v: unknown = isGroup(tr) ? tr[key] : undefined;
      return fits(base, v) ? v : base;
    },
    set() {
      return false;
    },
  });
}

/**
 * Declare an English catalogue under namespace `ns` (its file's path under `src/`, without `.ts`:
 * `slides/keyframing/text`). Returns the catalogue as the code reads it: each read gives the active
 * language's message, or the English one where the language has none.
 */
export function messages<T extends MessageGroup>(ns: string, en: T): T {
  if (sources.has(ns) && sources.get(ns) !== en)
    throw new RangeError(`messages: namespace "${ns}" is declared twice`);
  sources.set(ns, en);
  return view(en, ns, []);
}

/** The English catalogue of a namespace, as declared (tests and tools). */
export function sourceOf(ns: string): MessageGroup | undefined {
  return sources.get(ns);
}

/** Every namespace declared so far (the modules that declare them must have been imported). */
export function namespaces(): string[] {
  return [...sources.keys()];
}

/**
 * The keys of `en` that `tr` lacks, or gives in another shape (a string for a function, a list of
 * another length), as dotted paths: what a translator has left to do.
 */
export function missingKeys(en: MessageGroup, tr: unknown, prefix = ''): string[] {
  const out: string[] = [];
  for (const [k, v] of Object.entries(en)) {
    const path = prefix + k;
    const t = isGroup(tr) ? tr[k] : undefined;
    if (isGroup(v)) out.push(...missingKeys(v, t, `${path}.`));
    else if (!fits(v, t)) out.push(path);
  }
  return out;
}

/** The keys of `tr` that English does not have (a renamed or deleted English key): dead translations. */
export function extraKeys(en: MessageGroup, tr: unknown, prefix = ''): string[] {
  if (!isGroup(tr)) return [];
  const out: string[] = [];
  for (const [k, t] of Object.entries(tr)) {
    const path = prefix + k;
    if (!Object.hasOwn(en, k)) out.push(path);
    else if (isGroup(en[k])) out.push(...extraKeys(en[k] as MessageGroup, t, `${path}.`));
  }
  return out;
}
