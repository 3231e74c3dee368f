/**
 * Formulas typeset late (KaTeX loads on first use) change the page's layout: a panel below one moves
 * without changing size, so no ResizeObserver fires and its picture would stay where it was drawn.
 * formula.ts announces each late typesetting here; the stage listens and redraws.
 */
const listeners = new Set<() => void>();

export function onTypeset(cb: () => void): () => void {
  listeners.add(cb);
  return () => listeners.delete(cb);
}

export function typesetDone(): void {
  for (const cb of listeners) cb();
}
