import { studyHelpLine } from './chrome';
import type { Mode } from '../url/mode';

/**
 * The help (?) lists exactly the keys the deck has, each with one meaning. reveal.js's own table
 * names aliases the deck turns off (H, J, K, L as vi-style navigation: here J, K, L drive the
 * demo's clock), so the deck writes the table itself when reveal opens its help.
 */

/** reveal.js keys turned off (keyCode → null in reveal's `keyboard` config): aliases and features the deck does not offer. */
export const REVEAL_KEYS_OFF: Readonly<Record<number, null>> = {
  72: null, // H: "navigate left", beside our J/K/L demo keys
  65: null, // A: auto-slide (there is none)
  67: null, // C: close an overlay (Esc does)
  86: null, // V, and ':' ';' below: more aliases of B (black screen)
  58: null,
  59: null,
  112: null, // F1: a second help key
};

/** Each row: the keys, and their one meaning. */
export function helpRows(mode: Mode): [keys: string, meaning: string][] {
  // An embed holds one slide (deck/embed/one-slide.ts): its steps, the demo's keys, and nothing of the deck.
  const steps: [string, string][] =
    mode === 'embed'
      ? [
          ['→ , ↓ , Space , PageDown , N', 'Next step of this slide (Next ›)'],
          ['← , ↑ , Shift+Space , PageUp , P', 'Previous step (‹ Back)'],
        ]
      : [];
  const demo: [string, string][] = [
    ['K', 'Play / pause the demo'],
    ['J , L', 'Step the demo back / forward'],
    ['D', 'Dark / light theme'],
    ['Ctrl+Z', 'Undo the last change to the demo'],
  ];
  if (mode === 'embed')
    return [
      ...steps,
      ['F', 'Fullscreen (if the course page allows it)'],
      ...demo,
      ['?', 'This help'],
      ['Esc', 'Close this help'],
    ];
  const rows: [string, string][] = [
    ['→ , ↓ , Space , PageDown , N', 'Next step, or the next slide'],
    ['← , ↑ , Shift+Space , PageUp , P', 'Previous step, or the previous slide'],
    ['Alt+← , Alt+→', 'Previous / next slide, skipping steps'],
    ['Home , End , Shift+← , Shift+→', 'First / last slide'],
    ['G', 'Jump to a slide by number'],
    ['O , Esc', 'Overview of all slides (Enter opens the one chosen)'],
    ['F', 'Fullscreen'],
    ['B , .', 'Black screen (pause); again to come back'],
  ];
  if (mode === 'deck') rows.push(['S', 'Speaker view: notes, next slide, timer; it steers this window']);
  rows.push(...demo, ['?', 'This help']);
  return rows;
}

/**
 * Replace the table of reveal's open help overlay with the deck's, and add under it the way to the
 * study view (`studyLink()`: the link to this slide in its state there).
 */
export function fillHelp(mode: Mode, studyLink: () => string): void {
  const root = document.querySelector('.r-overlay-help-content');
  const old = root?.querySelector('table');
  if (!root || !old) return;
  const table = document.createElement('table');
  table.className = 'deck-help';
  const head = table.createTHead().insertRow();
  for (const t of ['Key', 'Action']) {
    const th = document.createElement('th');
    th.scope = 'col';
    th.textContent = t;
    head.append(th);
  }
  const body = table.createTBody();
  for (const [keys, meaning] of helpRows(mode)) {
    const tr = body.insertRow();
    tr.insertCell().textContent = keys;
    tr.insertCell().textContent = meaning;
  }
  old.replaceWith(table);
  root.append(studyHelpLine(studyLink()));
}
