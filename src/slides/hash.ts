/**
 * The permalink in `location.hash`: `#/<slide-id>` or `#/<slide-id>?<params query>`,
 * and the `<iframe>` snippet that embeds one slide in a course page.
 */

import { safeDecode } from './params';

/** A slide id: lower-case letters, digits and dashes, at most 64 characters. */
const ID_RE = /^[a-z0-9-]{1,64}$/;
/** Longest id text worth decoding: 64 characters, each at most one 3-character escape. */
const MAX_RAW_ID = 64 * 3;

/**
 * `location.hash` → slide id and raw query (still percent-encoded: `parseParams` decodes it).
 * Accepts `#/id`, `#/id?q`, `#id` (no slash), `/id`, a trailing slash, `''` and garbage; the id is
 * percent-decoded safely and is null unless it matches `^[a-z0-9-]+$` and has at most 64 characters.
 * Never throws.
 */
export function parseHash(hash: string): { id: string | null; query: string } {
  if (typeof hash !== 'string') return { id: null, query: '' };
  let rest = hash.startsWith('#') ? hash.slice(1) : hash;
  if (rest.startsWith('/')) rest = rest.slice(1);
  const q = rest.indexOf('?');
  let raw = q < 0 ? rest : rest.slice(0, q);
  const query = q < 0 ? '' : rest.slice(q + 1);
  if (raw.endsWith('/')) raw = raw.slice(0, -1);
  const decoded = raw.length <= MAX_RAW_ID ? safeDecode(raw) : null;
  return { id: decoded !== null && ID_RE.test(decoded) ? decoded : null, query };
}

/** Slide id and query → `#/id`, or `#/id?query` when the query is not empty (a leading `?` is dropped). */
export function formatHash(id: string, query: string): string {
  const q = query.startsWith('?') ? query.slice(1) : query;
  return q === '' ? `#/${encodeURIComponent(id)}` : `#/${encodeURIComponent(id)}?${q}`;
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
 * A copy-paste `<iframe>` that embeds one slide in embed mode:
 * `src` is `baseUrl` (its own `#fragment` dropped) plus `?embed` (or `&embed` when it already has a
 * query) plus `formatHash(id, query)`; 16:9, responsive, lazy, fullscreen allowed.
 * Attribute values are HTML-escaped (& < > " ').
 */
export function embedSnippet(baseUrl: string, id: string, query: string, title: string): string {
  const hashAt = baseUrl.indexOf('#');
  const base = hashAt < 0 ? baseUrl : baseUrl.slice(0, hashAt);
  const sep = !base.includes('?') ? '?' : base.endsWith('?') || base.endsWith('&') ? '' : '&';
  const src = `${base}${sep}embed${formatHash(id, query)}`;
  return (
    `<iframe src="${escapeHtml(src)}" title="${escapeHtml(title)}" width="960" height="540"` +
    ` style="border:0;aspect-ratio:16/9;width:100%;height:auto" loading="lazy" allow="fullscreen"></iframe>`
  );
}
