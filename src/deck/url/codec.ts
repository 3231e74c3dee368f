import type { ParamField, ParamSpec, ParamValues } from '../../slides/kit/schema';
import {
  clampParams,
  defaults,
  inOrder,
  quantiseParsed,
  valueEqual,
  valuesFrom,
  type AnyValue,
} from '../state/values';

/**
 * The URL's text: the permalink `#/<slide-id>?<params>` (the hash is ours; the query before it
 * carries the page's mode words, `?embed`, `?speaker`, `?print-pdf`), the one id pattern, and the
 * one way to build a link. Everything here reads untrusted text and never throws.
 */

/** A slide id: lower-case letters, digits and dashes, at most 64 characters. */
export const SLIDE_ID = /^[a-z0-9-]{1,64}$/;
/** Longest id text worth decoding: 64 characters, each at most one 3-character escape. */
const MAX_RAW_ID = 64 * 3;
/** Longest query `parseParams` looks at; anything longer yields all defaults without being scanned. */
const MAX_QUERY_LENGTH = 8192;
/** A decimal number, optionally signed, with optional fraction and exponent; nothing else. */
const NUMBER_RE = /^[+-]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?$/;
/** Query words that choose how the page runs; a link to a slide drops them and keeps the rest. */
const MODE_WORDS = new Set(['embed', 'speaker', 'print-pdf', 'notes', 'report', 'resize', 'view', 'pair']);

/** `decodeURIComponent` that returns null instead of throwing (e.g. on `%E0%A4%A` or a lone surrogate). */
export function safeDecode(s: string): string | null {
  try {
    return decodeURIComponent(s);
  } catch {
    return null;
  }
}

function splitHash(hash: string): { raw: string; query: string } {
  let rest = hash.startsWith('#') ? hash.slice(1) : hash;
  if (rest.startsWith('/')) rest = rest.slice(1);
  const q = rest.indexOf('?');
  const raw = q < 0 ? rest : rest.slice(0, q);
  return { raw: raw.endsWith('/') ? raw.slice(0, -1) : raw, query: q < 0 ? '' : rest.slice(q + 1) };
}

/**
 * `location.hash` → slide id and raw query (still percent-encoded: `parseParams` decodes it).
 * Accepts `#/id`, `#/id?q`, `#id` (no slash), `/id`, a trailing slash, `''` and garbage; the id is
 * percent-decoded safely and is null unless it matches SLIDE_ID. Never throws.
 */
export function parseHash(hash: string): { id: string | null; query: string } {
  if (typeof hash !== 'string') return { id: null, query: '' };
  const { raw, query } = splitHash(hash);
  const decoded = raw.length <= MAX_RAW_ID ? safeDecode(raw) : null;
  return { id: decoded !== null && SLIDE_ID.test(decoded) ? decoded : null, query };
}

/** The slide name a hash asks for, valid or not, as text to show ("No slide named …"); at most 64 characters. */
export function askedId(hash: string): string {
  if (typeof hash !== 'string') return '';
  const { raw } = splitHash(hash);
  return (safeDecode(raw.slice(0, MAX_RAW_ID)) ?? raw).slice(0, 64);
}

/** Slide id and query → `#/id`, or `#/id?query` when the query is not empty (a leading `?` is dropped). */
export function formatHash(id: string, query: string): string {
  const q = query.startsWith('?') ? query.slice(1) : query;
  return q === '' ? `#/${encodeURIComponent(id)}` : `#/${encodeURIComponent(id)}?${q}`;
}

/**
 * The page's address without its hash and without the mode words of its query (other words, a
 * course site's `lang=en`, stay): the base every link to a slide is built on.
 */
export function pageBase(href: string): string {
  const noHash = href.split('#')[0]!;
  const q = noHash.indexOf('?');
  if (q < 0) return noHash;
  const keep = noHash
    .slice(q + 1)
    .split('&')
    .filter((w) => w !== '' && !MODE_WORDS.has((safeDecode(w.split('=')[0]!) ?? '').toLowerCase()));
  return keep.length ? `${noHash.slice(0, q)}?${keep.join('&')}` : noHash.slice(0, q);
}

/**
 * A link to slide `id` with `query` as its state: `base` (from pageBase) plus the mode word
 * `mode` (e.g. `embed`) if any, plus the hash. The one way links are built, for Copy link, the
 * embed snippet, the full-lecture link of an embed and the print's page links.
 */
export function slideLink(base: string, id: string, query: string, mode = ''): string {
  const b = pageBase(base);
  const withMode = mode === '' ? b : `${b}${b.includes('?') ? '&' : '?'}${mode}`;
  return withMode + formatHash(id, query);
}

const HTML_ESCAPES: Readonly<Record<string, string>> = {
  '&': '&amp;',
  '<': '&lt;',
  '>': '&gt;',
  '"': '&quot;',
  "'": '&#39;',
};

/** Escapes the five characters that matter in HTML text and quoted attribute values. */
function escapeHtml(s: string): string {
  return s.replace(/[&<>"']/g, (c) => HTML_ESCAPES[c] ?? c);
}

/**
 * A copy-paste `<iframe>` that embeds one slide in embed mode (`slideLink(base, id, query,
 * 'embed')`): 16:9, responsive, lazy, fullscreen allowed. Attribute values are HTML-escaped.
 */
export function embedSnippet(base: string, id: string, query: string, title: string): string {
  const src = slideLink(base, id, query, 'embed');
  return (
    `<iframe src="${escapeHtml(src)}" title="${escapeHtml(title)}" width="960" height="540"` +
    ` style="border:0;aspect-ratio:16/9;width:100%;height:auto" loading="lazy" allow="fullscreen"></iframe>`
  );
}

// ---------------------------------------------------------------- the params query

/** A strictly decimal number (no hex, no blanks, no empty string) that is finite, else undefined. */
function parseNumber(s: string): number | undefined {
  if (!NUMBER_RE.test(s)) return undefined;
  const x = Number(s);
  return Number.isFinite(x) ? x : undefined;
}

/** Decoded URL text → the field's quantised value, or undefined if it is not acceptable. */
function parseValue(field: ParamField, s: string): AnyValue | undefined {
  switch (field.kind) {
    case 'number':
    case 'int': {
      const x = parseNumber(s);
      return x === undefined ? undefined : quantiseParsed(field, x);
    }
    case 'bool':
      return s === '1' || s === 'true' ? true : s === '0' || s === 'false' ? false : undefined;
    case 'enum':
      return field.options.includes(s) ? s : undefined;
    case 'points': {
      const pts = s === '' ? [] : s.split(';');
      if (pts.length < field.minLength || pts.length > field.maxLength) return undefined;
      const out: number[][] = [];
      for (const p of pts) {
        const cs = p.split(',');
        if (cs.length !== field.dimension) return undefined;
        const q: number[] = [];
        for (const c of cs) {
          const x = parseNumber(c);
          if (x === undefined) return undefined;
          q.push(x);
        }
        out.push(q);
      }
      return quantiseParsed(field, out);
    }
  }
}

/**
 * A query string (`n=5&show=0&pts=0.1,0.2;0.3,-0.4`, a leading `?` allowed) → valid values.
 * Keys and values are percent-decoded safely (`+` is not a space); unknown keys are ignored;
 * a field that is absent or whose every occurrence is invalid gets its default; when a key occurs
 * more than once the last valid occurrence wins; `atLeast` pairs come out in order. A query longer
 * than 8192 characters yields all defaults without being scanned. Never throws.
 */
export function parseParams<S extends ParamSpec>(spec: S, query: string): ParamValues<S> {
  if (typeof query !== 'string' || query.length > MAX_QUERY_LENGTH) return defaults(spec);
  const found = new Map<string, AnyValue>();
  const body = query.startsWith('?') ? query.slice(1) : query;
  for (const pair of body.split('&')) {
    const eq = pair.indexOf('=');
    if (eq < 0) continue;
    const key = safeDecode(pair.slice(0, eq));
    const field = key !== null && Object.hasOwn(spec, key) ? spec[key] : undefined;
    if (key === null || field === undefined) continue;
    const text = safeDecode(pair.slice(eq + 1));
    const value = text === null ? undefined : parseValue(field, text);
    if (value !== undefined) found.set(key, value);
  }
  return inOrder(
    spec,
    valuesFrom(spec, (key) => found.get(key)),
    new Set(),
  );
}

function formatValue(field: ParamField, v: AnyValue): string {
  switch (field.kind) {
    case 'bool':
      return v ? '1' : '0';
    case 'enum':
      return encodeURIComponent(v as string);
    case 'points': // numbers print as [0-9.e+-]: only "+" needs escaping; "," and ";" stay readable
      return (v as number[][]).map((p) => p.map((c) => encodeURIComponent(String(c))).join(',')).join(';');
    default:
      return encodeURIComponent(String(v)); // shortest round-trip decimal
  }
}

/**
 * Values → the query part of a permalink: only fields that differ from their default, in spec
 * order, `""` when all are default. Values are first passed through `clampParams` (a link leaves
 * the page: it must parse back to exactly what is on screen, whatever a caller handed in).
 */
export function serializeParams<S extends ParamSpec>(spec: S, values: ParamValues<S>): string {
  const v = clampParams(spec, values) as Record<string, AnyValue>;
  const parts: string[] = [];
  for (const key of Object.keys(spec)) {
    const field = spec[key] as ParamField;
    if (!valueEqual(field, v[key], field.default))
      parts.push(`${encodeURIComponent(key)}=${formatValue(field, v[key]!)}`);
  }
  return parts.join('&');
}
