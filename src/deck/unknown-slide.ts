import { formatHash } from './codec';
import { closestId } from './suggest';
import './unknown-slide.css';

/**
 * The notice for an address that names no slide of the deck (`#/lagrange-wigle`): what was asked
 * for, the nearest id as a link ("Did you mean …?"), and, when the deck shows its first slide
 * instead, that it does. Never a silent fallback: a course author who mistyped an embed's id sees
 * it at once.
 */
export interface UnknownSlideNotice {
  /** The notice's words, for the live region. */
  readonly text: string;
  remove(): void;
}

/**
 * Show the notice at the top of `host`. `ids` are the registry's ids (for the suggestion);
 * `fallback`: the deck shows its first slide instead (`instead`: how the page says so, if not
 * "Showing the first slide instead."). `follow(id)` is how the link goes there: an embed replaces
 * its address (the host page's Back button must not navigate inside the frame).
 */
export function showUnknownSlide(
  host: HTMLElement,
  o: { asked: string; ids: readonly string[]; fallback: boolean; follow?: (id: string) => void; instead?: string },
): UnknownSlideNotice {
  host.querySelector(':scope > .unknown-slide')?.remove();
  const suggestion = closestId(o.asked, o.ids);
  const el = document.createElement('div');
  el.className = 'unknown-slide';
  el.setAttribute('data-prevent-swipe', '');
  const p = document.createElement('p');
  p.append(o.asked === '' ? 'This address names no slide (add #/ and a slide id).' : `No slide named '${o.asked}'.`);
  if (suggestion) {
    const a = document.createElement('a');
    a.href = formatHash(suggestion, '');
    a.textContent = `'${suggestion}'`;
    if (o.follow) {
      const follow = o.follow;
      a.addEventListener('click', (e) => {
        e.preventDefault();
        follow(suggestion);
      });
    }
    p.append(' Did you mean ', a, '?');
  }
  if (o.fallback) p.append(` ${o.instead ?? 'Showing the first slide instead.'}`);
  const close = document.createElement('button');
  close.type = 'button';
  close.className = 'unknown-slide-close';
  close.textContent = '×';
  close.setAttribute('aria-label', 'Dismiss this notice');
  const remove = (): void => el.remove();
  close.addEventListener('click', remove);
  el.append(p, close);
  host.append(el);
  return { text: p.textContent ?? '', remove };
}

/** The one place for the notice on a page: showing another replaces it; the deck clears it when an address names a slide again. */
export class UnknownSlideSlot {
  private notice: UnknownSlideNotice | null = null;

  constructor(
    private readonly host: HTMLElement,
    private readonly ids: readonly string[],
    private readonly o: { follow?: (id: string) => void; instead?: string } = {},
  ) {}

  /** Show the notice for `asked` (see showUnknownSlide); returns its words for the live region. */
  show(asked: string, fallback: boolean): string {
    this.notice?.remove();
    this.notice = showUnknownSlide(this.host, { asked, ids: this.ids, fallback, ...this.o });
    return this.notice.text;
  }

  clear(): void {
    this.notice?.remove();
    this.notice = null;
  }
}
