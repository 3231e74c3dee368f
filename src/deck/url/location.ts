import { askedId, formatHash, pageBase, parseHash, slideLink } from './codec';

/** What the address bar says: which slide, with what state (still as text), and what was asked for. */
export interface Place {
  readonly id: string | null;
  readonly query: string;
  /** The id text the hash named, valid or not (for "no slide named …"). */
  readonly asked: string;
}

/**
 * The address bar, after reveal.js's Location controller: reads the permalink, writes it
 * (a slide change as a history entry, a change of state at most once a second, since a drag
 * changes it every frame), and reports Back/Forward and edited hashes. In an embed every write
 * replaces, so the host page's Back button never navigates inside the frame.
 */
export class Location {
  private timer = 0;
  private lastWrite = 0;
  private bound = false;
  /** Least time between two rewrites of the permalink while the state changes. */
  static readonly THROTTLE_MS = 1000;

  constructor(
    private readonly opts: {
      /** Never push history entries (an embed). */
      replaceOnly: boolean;
      /** The slide on screen and its state as a query, or null before the first mount. */
      current: () => { id: string; query: string } | null;
      /** The address changed under us (Back, Forward, an edited hash). */
      onNavigate: (place: Place) => void;
    },
  ) {}

  read(): Place {
    return { ...parseHash(location.hash), asked: askedId(location.hash) };
  }

  /** A link to the current slide and state, for Copy link and an embed's way out. */
  link(mode = ''): string {
    const c = this.opts.current();
    return c ? slideLink(location.href, c.id, c.query, mode) : pageBase(location.href);
  }

  /** Write the current slide and state now: a new history entry when `push` (a slide change). */
  write(push: boolean): void {
    const c = this.opts.current();
    if (!c) return;
    const h = formatHash(c.id, c.query);
    if (h === location.hash) return;
    try {
      if (push && !this.opts.replaceOnly) history.pushState(null, '', h);
      else history.replaceState(null, '', h);
    } catch {
      /* some sandboxes refuse history writes; the deck still works */
    }
  }

  /** The state changed: rewrite the permalink, at most once per THROTTLE_MS. */
  schedule(): void {
    if (this.timer) return;
    const wait = Math.max(0, Location.THROTTLE_MS - (performance.now() - this.lastWrite));
    this.timer = window.setTimeout(() => {
      this.timer = 0;
      this.lastWrite = performance.now();
      this.write(false);
    }, wait);
  }

  bind(): void {
    if (this.bound) return;
    this.bound = true;
    window.addEventListener('popstate', this.changed);
    window.addEventListener('hashchange', this.changed);
  }

  unbind(): void {
    this.bound = false;
    window.removeEventListener('popstate', this.changed);
    window.removeEventListener('hashchange', this.changed);
    window.clearTimeout(this.timer);
    this.timer = 0;
  }

  private readonly changed = (): void => this.opts.onNavigate(this.read());
}
