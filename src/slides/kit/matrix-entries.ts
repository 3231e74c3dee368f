import { bmatrix, katexReady, num } from '../../scene/formula/formula';
import './matrix-entries.css';
import kitText from './text';

/**
 * Matrices whose entries a student can point at: each entry of a KaTeX bmatrix carries
 * data-entry="<tag>-<row>-<column>" (KaTeX's \htmlData), is focusable, and hover or focus on it
 * calls the slide back with its row and column, so the slide can light up the geometric term that
 * entry multiplies (M's column c multiplies B's row c in P(u) = Uᵀ M B).
 */

/** A bmatrix with every entry tagged; numbers formatted with `digits` decimals. */
export function taggedMatrix(
  rows: readonly (readonly (number | string)[])[],
  tag: string,
  digits = 0,
): string {
  return bmatrix(
    rows.map((r, i) =>
      r.map((v, j) => `\\htmlData{entry=${tag}-${i}-${j}}{${typeof v === 'number' ? num(v, digits) : v}}`),
    ),
  );
}

/** The tagged entries of `tag` in `root` at row r (or column c when `by` is 'column'). */
export function entriesOf(
  root: HTMLElement,
  tag: string,
  index: number,
  by: 'row' | 'column',
): HTMLElement[] {
  return [...root.querySelectorAll<HTMLElement>(`[data-entry^="${tag}-"]`)].filter((e) => {
    const [, r, c] = (e.dataset.entry ?? '').split('-');
    return Number(by === 'row' ? r : c) === index;
  });
}

/** Mark `els` as lit (the CSS class of matrix-entries.css), unmarking whatever `root` had lit. */
export function light(root: HTMLElement, els: readonly HTMLElement[]): void {
  for (const e of root.querySelectorAll('.entry-lit')) e.classList.remove('entry-lit');
  for (const e of els) e.classList.add('entry-lit');
}

/**
 * Hover and focus on the entries of `tag` inside `root`: `on(r, c)` when one is pointed at, `on(null)`
 * when none is. Entries become keyboard-focusable with `label(r, c)` as their name, also after KaTeX
 * typesets the formula again (a live formula re-renders when its shape changes).
 */
export function entryFocus(
  root: HTMLElement,
  tag: string,
  label: (r: number, c: number) => string,
  on: (entry: readonly [number, number] | null) => void,
): () => void {
  const at = (t: EventTarget | null): [number, number] | null => {
    const e = (t as Element | null)?.closest?.<HTMLElement>(`[data-entry^="${tag}-"]`);
    if (!e) return null;
    const [, r, c] = e.dataset.entry!.split('-');
    return [Number(r), Number(c)];
  };
  const enter = (ev: Event): void => {
    const rc = at(ev.target);
    if (rc) on(rc);
  };
  const leave = (ev: Event): void => {
    const to = (ev as FocusEvent | PointerEvent).relatedTarget;
    if (!at(to)) on(null);
  };
  const prepare = (): void => {
    // KaTeX hides its visual HTML from assistive technology (aria-hidden): entries inside it could
    // not be focused by name. Such a formula becomes a labelled group whose entries are buttons.
    for (const h of root.querySelectorAll<HTMLElement>('.katex-html[aria-hidden="true"]')) {
      if (!h.querySelector(`[data-entry^="${tag}-"]`)) continue;
      h.removeAttribute('aria-hidden');
      h.setAttribute('role', 'group');
      h.setAttribute('aria-label', kitText.matrixEntries);
    }
    for (const e of root.querySelectorAll<HTMLElement>(`[data-entry^="${tag}-"]`)) {
      if (e.tabIndex === 0) continue;
      const [, r, c] = e.dataset.entry!.split('-');
      e.tabIndex = 0;
      e.setAttribute('role', 'button');
      // the name is the entry as shown (a live number changes); what it multiplies is its description
      e.setAttribute('aria-description', label(Number(r), Number(c)));
    }
  };
  root.addEventListener('pointerover', enter);
  root.addEventListener('pointerout', leave);
  root.addEventListener('focusin', enter);
  root.addEventListener('focusout', leave);
  const watch = new MutationObserver(prepare);
  watch.observe(root, { childList: true, subtree: true });
  void katexReady().then(prepare);
  prepare();
  return () => {
    watch.disconnect();
    root.removeEventListener('pointerover', enter);
    root.removeEventListener('pointerout', leave);
    root.removeEventListener('focusin', enter);
    root.removeEventListener('focusout', leave);
  };
}
