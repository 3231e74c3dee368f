/** How the page was opened: the full deck, one embedded slide, the speaker view, or print. */
export type Mode = 'deck' | 'embed' | 'speaker' | 'print';

export function modeFromSearch(search: string): Mode {
  const words = new Set(
    search
      .replace(/^\?/, '')
      .split('&')
      .map((w) => w.split('=')[0]!.toLowerCase()),
  );
  if (words.has('print-pdf')) return 'print';
  if (words.has('embed')) return 'embed';
  if (words.has('speaker')) return 'speaker';
  return 'deck';
}
