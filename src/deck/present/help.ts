import { studyHelpLine } from './chrome';
import type { Mode } from '../url/mode';
import { currentLang, SOURCE_LANG } from '../../i18n';
import text from '../text';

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
  const t = text.help;
  // An embed holds one slide (deck/embed/one-slide.ts): its steps, the demo's keys, and nothing of the deck.
  const steps: [string, string][] =
    mode === 'embed'
      ? [
          ['→ , ↓ , Space , PageDown , N', t.nextStepEmbed],
          ['← , ↑ , Shift+Space , PageUp , P', t.prevStepEmbed],
        ]
      : [];
  const demo: [string, string][] = [
    ['K', t.play],
    ['J , L', t.step],
    ['D', t.theme],
    ['Ctrl+Z', t.undo],
  ];
  if (mode === 'embed')
    return [...steps, ['F', t.fullscreenEmbed], ...demo, ['?', t.thisHelp], ['Esc', t.close]];
  const rows: [string, string][] = [
    ['→ , ↓ , Space , PageDown , N', t.next],
    ['← , ↑ , Shift+Space , PageUp , P', t.prev],
    ['Alt+← , Alt+→', t.skip],
    ['Home , End , Shift+← , Shift+→', t.firstLast],
    ['G', t.jump],
    ['O , Esc', t.overview],
    ['F', t.fullscreen],
    ['B , .', t.black],
  ];
  if (mode === 'deck') rows.push(['S', t.speaker]);
  rows.push(...demo, ['?', t.thisHelp]);
  return rows;
}

/**
 * Replace the table of reveal's open help overlay with the deck's, and add under it the way to the
 * study view (`studyLink()`: the link to this slide in its state there).
 */
export function fillHelp(mode: Mode, studyLink: () => string): void {
  const t = text.help;
  const root = document.querySelector('.r-overlay-help-content');
  const old = root?.querySelector('table');
  if (!root || !old) return;
  const table = document.createElement('table');
  table.className = 'deck-help';
  const head = table.createTHead().insertRow();
  for (const h of [t.key, t.action]) {
    const th = document.createElement('th');
    th.scope = 'col';
    th.textContent = h;
    head.append(th);
  }
  const body = table.createTBody();
  for (const [keys, meaning] of helpRows(mode)) {
    const tr = body.insertRow();
    const k = tr.insertCell();
    k.textContent = keys;
    if (currentLang() !== SOURCE_LANG) k.lang = 'en'; // the keys' names, as the keyboard writes them
    tr.insertCell().textContent = meaning;
  }
  old.replaceWith(table);
  const title = root.querySelector('.title');
  if (title) title.textContent = t.shortcuts;
  root.append(studyHelpLine(studyLink()));
}
