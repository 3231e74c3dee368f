import { safeDecode } from './codec';

/**
 * The one origin a query word names (`?embed&resize=<origin>`, `?embed&report=<origin>`): where an
 * embed may post a message to its course page, and only there. A message posted to `'*'` goes to
 * whatever page framed the slide; so the word must name one origin exactly, scheme, host and port
 * (`https://course.example.edu`, `http://localhost:8080`), and anything else (a path, a query, a
 * fragment, credentials, `*`, `null`, a scheme other than http(s), the word twice) is refused: null.
 * The word's name is matched without case, its value percent-decoded safely (`+` is a space, so
 * refused). Returns the origin as the browser spells it (`URL.origin`: lower-case host, no default port).
 */
export function originParam(search: string, word: string): string | null {
  const values: string[] = [];
  for (const w of search.replace(/^\?/, '').split('&')) {
    const eq = w.indexOf('=');
    const key = safeDecode(eq < 0 ? w : w.slice(0, eq));
    if (key?.toLowerCase() !== word) continue;
    values.push(eq < 0 ? '' : w.slice(eq + 1));
  }
  if (values.length !== 1) return null;
  const raw = safeDecode(values[0]!.replace(/\+/g, '%20'));
  if (!raw || raw.length > 256 || /\s/.test(raw)) return null;
  let url: URL;
  try {
    url = new URL(raw);
  } catch {
    return null;
  }
  if (url.protocol !== 'https:' && url.protocol !== 'http:') return null;
  if (url.username || url.password || url.search || url.hash) return null;
  // Exactly an origin: the text is the origin, give or take the case of the host and one final '/'.
  const text = raw.endsWith('/') ? raw.slice(0, -1) : raw;
  return text.toLowerCase() === url.origin.toLowerCase() ? url.origin : null;
}
