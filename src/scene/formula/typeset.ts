/**
 * Formulas typeset late (KaTeX loads on first use) change the page's layout: a panel below one moves
 * without changing size, so no ResizeObserver fires and its picture would stay where it was drawn.
 * formula.ts announces each late typesetting here; the stage listens and redraws.
 */
const listeners = new Set<() => void>();
let fontsHeard = false;

export function onTypeset(cb: () => void): () => void {
  listeners.add(cb);
  // A web font (KaTeX's, fetched when a formula first uses it) swapped in after the first layout
  // reflows the text around the panels just as a late formula does.
  if (!fontsHeard && typeof document !== 'undefined' && document.fonts?.addEventListener) {
    fontsHeard = true;
    document.fonts.addEventListener('loadingdone', typesetDone);
  }
  return () => listeners.delete(cb);
}

export function typesetDone(): void {
  for (const cb of listeners) cb();
}
