import { formatHash } from './codec';
import { closestId } from './suggest';
import './unknown-slide.css';
import text from '../text';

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

/** How the notice is placed and what it tells the page (see showUnknownSlide). */
export interface UnknownSlidePlacing {
  /** How the link goes to the suggested slide: an embed replaces its address (the host page's Back button must not navigate inside the frame). */
  follow?: (id: string) => void;
  /** How the page says what it shows instead, if not "Showing the first slide instead.". */
  instead?: string;
  /**
   * Puts the notice into the page's flow (the study view: before the section being read), where it
   * pushes the content down. Without it the notice is a band across the top of `host`, and the
   * slide (`host > .reveal`) starts below the band: it covers nothing.
   */
  place?: (el: HTMLElement) => void;
  /** The band's height changed (shown, wrapped anew, gone): reveal lays the slide out again. */
  relayout?: () => void;
}

/**
 * Show the notice in `host`. `ids` are the registry's ids (for the suggestion); `fallback`: the
 * deck shows something else instead (`instead` says what).
 */
export function showUnknownSlide(
  host: HTMLElement,
  o: { asked: string; ids: readonly string[]; fallback: boolean } & UnknownSlidePlacing,
): UnknownSlideNotice {
  host.querySelector('.unknown-slide')?.remove();
  const suggestion = closestId(o.asked, o.ids);
  const el = document.createElement('div');
  el.className = 'unknown-slide';
  el.setAttribute('data-prevent-swipe', '');
  const p = document.createElement('p');
  p.append(o.asked === '' ? text.unknown.noId : text.unknown.noSlide(o.asked));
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
    const keep = document.createElement('span');
    keep.className = 'unknown-slide-nowrap';
    keep.append(a, '?');
    p.append(text.unknown.didYouMean, keep);
  }
  if (o.fallback) p.append(` ${o.instead ?? text.unknown.instead}`);
  const close = document.createElement('button');
  close.type = 'button';
  close.className = 'unknown-slide-close';
  close.textContent = '×';
  close.setAttribute('aria-label', text.unknown.dismiss);
  el.append(p, close);
  let band: ResizeObserver | null = null;
  if (o.place) o.place(el);
  else {
    // A band across the top: its height is the slide's top margin, so the slide starts below it.
    host.prepend(el);
    host.classList.add('has-unknown-slide');
    const measure = (): void => {
      host.style.setProperty('--unknown-slide-band', `${Math.ceil(el.getBoundingClientRect().height)}px`);
      o.relayout?.();
    };
    measure();
    band = new ResizeObserver(measure);
    band.observe(el);
  }
  const remove = (): void => {
    if (!el.isConnected) return;
    el.remove();
    if (!band) return;
    band.disconnect();
    host.classList.remove('has-unknown-slide');
    host.style.removeProperty('--unknown-slide-band');
    o.relayout?.();
  };
  close.addEventListener('click', remove);
  return { text: p.textContent ?? '', remove };
}

/** The one place for the notice on a page: showing another replaces it; the deck clears it when an address names a slide again. */
export class UnknownSlideSlot {
  private notice: UnknownSlideNotice | null = null;

  constructor(
    private readonly host: HTMLElement,
    private readonly ids: readonly string[],
    private readonly o: UnknownSlidePlacing = {},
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
