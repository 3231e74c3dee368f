import text from '../text';
/**
 * Keys the deck must leave alone because the focused control uses them (reveal.js #149: an arrow
 * in a range input would also turn the slide). Returns true when the event belongs to the control.
 */
export function keyBelongsToControl(e: KeyboardEvent): boolean {
  const t = e.target as HTMLElement | null;
  if (!t || !(t instanceof HTMLElement)) return false;
  const tag = t.tagName;
  const role = t.getAttribute('role');
  if (t.isContentEditable || tag === 'TEXTAREA') return true;
  if (tag === 'INPUT') {
    const type = (t as HTMLInputElement).type;
    if (type === 'checkbox' || type === 'radio') return e.key === ' ' || e.key === 'Enter';
    return true; // range and text inputs use arrows, Home/End, PageUp/PageDown, letters
  }
  if (tag === 'SELECT') return true;
  if (role === 'slider' || role === 'spinbutton')
    return (
      e.key.startsWith('Arrow') ||
      e.key === 'Home' ||
      e.key === 'End' ||
      e.key === 'PageUp' ||
      e.key === 'PageDown' ||
      e.key === 'Delete' ||
      e.key === 'Backspace'
    );
  if (tag === 'BUTTON' || tag === 'A' || tag === 'SUMMARY' || role === 'button' || role === 'tab')
    return e.key === ' ' || e.key === 'Enter';
  return false;
}

/** The deck's own keys beside reveal's navigation, with their one meaning each (listed in help). */
export const DECK_KEYS = [
  {
    keyCode: 75,
    key: 'K',
    get description() {
      return text.help.play;
    },
  },
  {
    keyCode: 74,
    key: 'J',
    get description() {
      return text.help.stepBack;
    },
  },
  {
    keyCode: 76,
    key: 'L',
    get description() {
      return text.help.stepForward;
    },
  },
  {
    keyCode: 68,
    key: 'D',
    get description() {
      return text.help.theme;
    },
  },
  {
    keyCode: 90,
    key: 'Ctrl+Z',
    get description() {
      return text.help.undoShort;
    },
  },
] as const;

export interface DeckKeyActions {
  undo(): boolean;
  theme(): void;
  /** The demo's clock, if it has one. */
  clock(): { toggle(): void; step(dt: number): void } | undefined;
  /** Keys count only while the page has focus (an embedded frame scrolled past must not react). */
  active(): boolean;
  announce(text: string): void;
  /**
   * Turn the slide (or step) by ±1: what a clicker's PageDown / PageUp always do, even with the
   * focus in a slider that would otherwise take them.
   */
  turn?(by: 1 | -1): void;
}

/**
 * The deck's keys (K play, J/L step, D theme, Ctrl+Z undo), heard before reveal's: a key used by a
 * focused control stays with the control (a slider's arrows), and one of ours stops there. The
 * clicker keys (PageDown, PageUp) are never a control's: they always turn the slide.
 */
export function bindDeckKeys(a: DeckKeyActions): () => void {
  const onKey = (e: KeyboardEvent): void => {
    if (
      (e.key === 'PageDown' || e.key === 'PageUp') &&
      a.turn &&
      !e.ctrlKey &&
      !e.metaKey &&
      !e.altKey &&
      !e.shiftKey
    ) {
      if (!a.active()) return;
      e.preventDefault();
      e.stopPropagation();
      a.turn(e.key === 'PageDown' ? 1 : -1);
      return;
    }
    const undo = (e.ctrlKey || e.metaKey) && !e.shiftKey && e.key.toLowerCase() === 'z';
    if (keyBelongsToControl(e) && !undo) return;
    if (undo) {
      if (a.undo()) {
        e.preventDefault();
        a.announce(text.undone);
      }
      return;
    }
    if (e.ctrlKey || e.metaKey || e.altKey || !a.active()) return;
    const clock = a.clock();
    const k = e.key.toLowerCase();
    if (k === 'd') a.theme();
    else if (clock && k === 'k') clock.toggle();
    else if (clock && k === 'j') clock.step(-1 / 30);
    else if (clock && k === 'l') clock.step(1 / 30);
    else return;
    e.preventDefault();
    e.stopPropagation();
  };
  document.addEventListener('keydown', onKey, true);
  return () => document.removeEventListener('keydown', onKey, true);
}
