import { safeDecode } from './codec';

/**
 * The origin an embed reports its height to (`?embed&resize=<origin>`): the course page that asked
 * for it, and only that page. A height says little, but a message posted to `'*'` goes to whatever
 * page framed the slide; so the parameter must name one origin exactly, scheme, host and port
 * (`https://course.example.edu`, `http://localhost:8080`), and anything else (a path, a query,
 * credentials, `*`, `null`, a scheme other than http(s), a second `resize`) is refused: no message.
 * Returns the origin as the browser spells it (`URL.origin`), or null.
 */
export function parseResizeOrigin(search: string): string | null {
  const words = search.replace(/^\?/, '').split('&');
  const values: string[] = [];
  for (const w of words) {
    const eq = w.indexOf('=');
    const key = safeDecode(eq < 0 ? w : w.slice(0, eq));
    if (key?.toLowerCase() !== 'resize') continue;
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
