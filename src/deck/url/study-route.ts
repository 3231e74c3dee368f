import { safeDecode, slideLink } from './codec';
import type { Mode } from './mode';

/**
 * Which view of the lecture a page opens: the slides (reveal.js) or the study view (the whole
 * lecture as one scrolling page). `?view=study` and `?view=slides` choose; without either, a phone
 * (a narrow touch screen) gets the study view, since a projector slide scaled to a phone's width
 * is unreadable there. Reads untrusted text and never throws.
 */
export type View = 'study' | 'slides';

/** The `view=` word of a query (the last one that says something), or null. */
export function viewFromSearch(search: string): View | null {
  if (typeof search !== 'string' || search.length > 8192) return null;
  let view: View | null = null;
  for (const pair of search.replace(/^\?/, '').split('&')) {
    const eq = pair.indexOf('=');
    if (eq < 0 || (safeDecode(pair.slice(0, eq)) ?? '').toLowerCase() !== 'view') continue;
    const v = (safeDecode(pair.slice(eq + 1)) ?? '').trim().toLowerCase();
    if (v === 'study') view = 'study';
    else if (v === 'slides' || v === 'deck') view = 'slides';
  }
  return view;
}

/** The screen, as far as the choice of view goes. */
export interface Screen {
  width: number;
  height: number;
  /** The primary pointer is a finger (`(pointer: coarse)`). */
  coarse: boolean;
}

/** A phone: a touch screen whose short side is at most this many CSS px (tablets get the slides). */
export const PHONE_MAX_SHORT_SIDE = 600;

/**
 * True when the page should open as the study view: asked for, or a phone in the deck's own mode
 * that did not ask for the slides. Embeds, the speaker view and print keep their slides.
 */
export function opensStudy(search: string, mode: Mode, screen: Screen): boolean {
  if (mode !== 'deck') return false;
  const v = viewFromSearch(search);
  if (v) return v === 'study';
  const short = Math.min(screen.width, screen.height);
  return screen.coarse && short > 0 && short <= PHONE_MAX_SHORT_SIDE;
}

/** A link to slide `id` (with state `query`) in the study view, or in the slides (`view=slides`). */
export function viewLink(href: string, view: View, id: string, query: string): string {
  return slideLink(href, id, query, `view=${view}`);
}
