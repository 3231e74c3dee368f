import { layoutMode, marginFor, type LayoutMode } from './layout-mode';
import type { Mode } from '../url/mode';
import './reflow.css';

/** The part of reveal.js the layout switch needs. */
interface Configurable {
  configure(options: Record<string, unknown>): void;
  layout(): void;
}

/**
 * Decides the layout for the window now and on every resize or turn of the device, puts the class
 * `layout-reflow` on the document root while reflowing (all reflow CSS is scoped under it), and
 * switches reveal's own scaling off then (`disableLayout`). `onChange` hears each later switch.
 */
export function bindLayoutMode(
  mode: Mode,
  onChange: (m: LayoutMode) => void,
): { current(): LayoutMode; attach(deck: Configurable): void } {
  const html = document.documentElement;
  let now: LayoutMode = 'projector';
  let deck: Configurable | null = null;
  const decide = (first = false): void => {
    const next = layoutMode(window.innerWidth, window.innerHeight, mode, marginFor(mode));
    if (next === now && html.classList.contains('layout-reflow') === (next === 'reflow')) return;
    now = next;
    html.classList.toggle('layout-reflow', next === 'reflow');
    if (deck) {
      deck.configure({ disableLayout: next === 'reflow' });
      deck.layout();
    }
    if (!first) onChange(next);
  };
  decide(true);
  const again = (): void => decide();
  window.addEventListener('resize', again);
  window.addEventListener('orientationchange', again);
  return {
    current: () => now,
    /** From now on a switch reconfigures `d` (its options at construction carried the first decision). */
    attach(d) {
      deck = d;
    },
  };
}
