import './reflow-nav.css';
import text from '../text';

/**
 * The reflowing deck's own navigation: a bar at the foot of the window with Previous, where we are
 * and Next. reveal's arrows sit in the bottom right corner over the slide; over a scrolling column
 * they would cover its text and controls, so the reflow hides them and shows this bar instead,
 * outside the column. Next and Previous go through reveal's steps as → and ← do.
 */
export interface Navigable {
  prev(): void;
  next(): void;
  isFirstSlide(): boolean;
  isLastSlide(): boolean;
  getIndices(): { h: number; f?: number };
  availableFragments(): { prev: boolean; next: boolean };
}

export function reflowNav(
  host: HTMLElement,
  total: number,
): { el: HTMLElement; bind(deck: Navigable): void; update(): void } {
  const nav = document.createElement('nav');
  nav.className = 'reflow-nav';
  nav.setAttribute('aria-label', text.nav.label);
  const button = (label: string, text: string): HTMLButtonElement => {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = text;
    b.setAttribute('aria-label', label);
    return b;
  };
  const prev = button(text.nav.prevAria, text.nav.prev);
  const where = document.createElement('span');
  where.className = 'reflow-nav-where';
  const next = button(text.nav.nextAria, text.nav.next);
  nav.append(prev, where, next);
  host.append(nav);
  let deck: Navigable | null = null;
  const update = (): void => {
    if (!deck) return;
    const f = deck.availableFragments();
    prev.disabled = deck.isFirstSlide() && !f.prev;
    next.disabled = deck.isLastSlide() && !f.next;
    where.textContent = `${deck.getIndices().h + 1} / ${total}`;
  };
  return {
    el: nav,
    bind(d) {
      deck = d;
      prev.addEventListener('click', () => d.prev());
      next.addEventListener('click', () => d.next());
      update();
    },
    update,
  };
}
