import { revealScale } from '../layout/layout-mode';
import type { DeckRuntime } from '../present/runtime';
import { helpOverlay } from './help';
import { bindSwipe } from './swipe';
import './one-slide.css';

/**
 * An embed's runtime (`?embed`): one slide, its reveal steps and its layout, without reveal.js.
 * It implements the part of reveal's API the deck uses (runtime.ts) on the same DOM reveal builds
 * (`.reveal > .slides > section.present`, fragments `fragment visible current-fragment`) and
 * dispatches the same events on `.reveal`, so the deck's stylesheets, the slides and the tests
 * cannot tell the two apart. What an embed does not have (other slides, the overview, the black
 * screen, jump to slide) it does not offer either, and its help (?) lists only its keys.
 */

interface Options {
  width: number;
  height: number;
  margin: number;
  minScale: number;
  maxScale: number;
  /** The reflowing layout: the slide at native CSS size, neither sized nor scaled here. */
  disableLayout: boolean;
  help: boolean;
  /** Swipes step the slide (one-slide-swipe.ts). */
  touch: boolean;
  /** false: the key is not the deck's (a focused control's, or the frame has no focus). */
  keyboardCondition?: (e: KeyboardEvent) => boolean;
  /** keyCode → an action, or null: the key is taken and does nothing. */
  keyboard?: Record<number, ((e: KeyboardEvent) => void) | null>;
}

const DEFAULTS: Options = {
  width: 1920,
  height: 1080,
  margin: 0.04,
  minScale: 0.2,
  maxScale: 2,
  disableLayout: false,
  help: true,
  touch: true,
};

/** Keys that keep their meaning with Shift (Shift+Space: back; Shift+/: ?), as in reveal. */
const SHIFT_KEYS = new Set([32, 37, 38, 39, 40, 63, 78, 80, 191]);

export class OneSlide implements DeckRuntime {
  private readonly config: Options;
  private slides: HTMLElement | null = null;
  private section: HTMLElement | null = null;
  private fragments: HTMLElement[] = [];
  /** The index of the last fragment shown; -1: none (step 0). */
  private f = -1;
  private scale = 1;
  private readonly bindings = new Map<number, () => void>();
  private help: { close(): void } | null = null;

  constructor(
    private readonly el: HTMLElement,
    options: Record<string, unknown>,
  ) {
    this.config = { ...DEFAULTS, ...(options as Partial<Options>) };
  }

  initialize(): Promise<void> {
    const el = this.el;
    // The classes and attributes reveal gives an embedded deck's root (it is its own viewport).
    el.classList.add('reveal-viewport', 'none', 'embedded');
    el.setAttribute('role', 'application');
    el.dataset.transitionSpeed = 'default';
    el.dataset.backgroundTransition = 'none';
    this.slides = el.querySelector<HTMLElement>(':scope > .slides');
    this.section = this.slides?.querySelector<HTMLElement>(':scope > section') ?? null;
    if (this.section) {
      this.section.classList.add('present');
      this.section.style.display = 'block';
      this.fragments = [...this.section.querySelectorAll<HTMLElement>('.fragment')];
      this.fragments.forEach((fr, i) => (fr.dataset.fragmentIndex = String(i)));
      this.section.dataset.fragment = '-1';
    }
    this.layout();
    window.addEventListener('resize', () => this.layout());
    document.addEventListener('keydown', (e) => this.onKey(e));
    if (this.config.touch)
      bindSwipe(el, (by) => (this.help ? undefined : by > 0 ? this.next() : this.prev()));
    el.classList.add('ready');
    this.dispatch('ready');
    return Promise.resolve();
  }

  on(type: string, listener: (e: Event) => void): void {
    this.el.addEventListener(type, listener);
  }

  getIndices(): { h: number; v: number; f?: number } {
    return this.f >= 0 ? { h: 0, v: 0, f: this.f } : { h: 0, v: 0 };
  }

  navigateFragment(index = this.f): boolean {
    if (!this.fragments.length || !Number.isFinite(index)) return false;
    const to = Math.min(Math.max(Math.trunc(index), -1), this.fragments.length - 1);
    if (to === this.f) return false;
    const shown: HTMLElement[] = [];
    const hidden: HTMLElement[] = [];
    this.fragments.forEach((fr, i) => {
      const visible = i <= to;
      if (visible !== fr.classList.contains('visible')) (visible ? shown : hidden).push(fr);
      fr.classList.toggle('visible', visible);
      fr.classList.toggle('current-fragment', i === to);
    });
    this.f = to;
    if (this.section) this.section.dataset.fragment = String(to);
    if (hidden.length) this.dispatch('fragmenthidden', { fragment: hidden[0], fragments: hidden });
    if (shown.length) this.dispatch('fragmentshown', { fragment: shown[0], fragments: shown });
    return true;
  }

  /** The next step; the last step stays (there is no next slide). */
  next(): void {
    if (this.f < this.fragments.length - 1) this.navigateFragment(this.f + 1);
  }

  /** The previous step; the first step stays. */
  prev(): void {
    if (this.f >= 0) this.navigateFragment(this.f - 1);
  }

  /** There is one slide: it is the one shown. */
  slide(): void {}

  isFirstSlide(): boolean {
    return true;
  }

  isLastSlide(): boolean {
    return true;
  }

  availableFragments(): { prev: boolean; next: boolean } {
    return { prev: this.f >= 0, next: this.f < this.fragments.length - 1 };
  }

  isOverview(): boolean {
    return false;
  }

  configure(options: Record<string, unknown>): void {
    Object.assign(this.config, options);
    this.layout();
  }

  /**
   * reveal's layout of an embedded slide: the width x height slide scaled to the frame less its
   * margin, clamped to [minScale, maxScale] and rounded to hundredths, centred. Reflowing
   * (`disableLayout`), the slide keeps its native size and the column's CSS lays it out.
   */
  layout(): void {
    const slides = this.slides;
    if (!slides) return;
    const { width, height } = this.config;
    const vw = this.el.offsetWidth;
    const vh = this.el.offsetHeight;
    const old = this.scale;
    if (this.config.disableLayout) {
      for (const p of ['width', 'height', 'left', 'top', 'bottom', 'right', 'transform', 'zoom'] as const)
        slides.style[p] = '';
      this.scale = 1;
    } else {
      this.scale = revealScale(vw, vh, this.config);
      slides.style.width = `${width}px`;
      slides.style.height = `${height}px`;
      slides.style.zoom = '';
      const scaled = this.scale !== 1;
      slides.style.left = scaled ? '50%' : '';
      slides.style.top = scaled ? '50%' : '';
      slides.style.bottom = scaled ? 'auto' : '';
      slides.style.right = scaled ? 'auto' : '';
      slides.style.transform = scaled ? `translate(-50%, -50%) scale(${this.scale})` : '';
      if (this.section) this.section.style.top = '';
    }
    const s = this.el.style;
    s.setProperty('--slide-width', `${width}px`);
    s.setProperty('--slide-height', `${height}px`);
    s.setProperty('--slide-scale', String(this.scale));
    s.setProperty('--viewport-width', `${vw}px`);
    s.setProperty('--viewport-height', `${vh}px`);
    if (old !== this.scale) this.dispatch('resize', { oldScale: old, scale: this.scale });
  }

  addKeyBinding(binding: { keyCode: number }, callback: () => void): void {
    this.bindings.set(binding.keyCode, callback);
  }

  /** reveal's keyboard, for what one slide has: steps, and the help. */
  private onKey(e: KeyboardEvent): void {
    const c = this.config;
    if (c.keyboardCondition && !c.keyboardCondition(e)) return;
    const active = document.activeElement as HTMLElement | null;
    if (active && (active.isContentEditable || /^(input|textarea)$/i.test(active.tagName))) return;
    const code = e.keyCode;
    // A modifier the key does not use: not ours (Ctrl+R, Alt+Tab, …); Alt+arrow stays ours, as in
    // reveal (it would skip the steps to another slide: there is none, and the frame's history stays).
    if (
      !((SHIFT_KEYS.has(code) && e.shiftKey) || e.altKey) &&
      (e.shiftKey || e.altKey || e.ctrlKey || e.metaKey)
    )
      return;
    const isHelpKey = (code === 191 || code === 63) && e.shiftKey;
    if (this.help) {
      if (code === 27 || isHelpKey) {
        this.closeHelp();
        e.preventDefault();
      }
      return;
    }
    let done = true;
    if (c.keyboard && code in c.keyboard) c.keyboard[code]?.(e);
    else if (this.bindings.has(code)) this.bindings.get(code)!();
    else if (e.altKey) done = [33, 34, 37, 38, 39, 40, 78, 80].includes(code);
    else if (code === 80 || code === 33 || ((code === 37 || code === 38) && !e.shiftKey)) this.prev();
    else if (code === 78 || code === 34 || ((code === 39 || code === 40) && !e.shiftKey)) this.next();
    else if (code === 32 && e.shiftKey) this.prev();
    else if (code === 32) this.next();
    else if (isHelpKey && c.help) this.openHelp();
    else if (code === 70) this.toggleFullscreen();
    else done = [37, 38, 39, 40].includes(code); // Shift+arrow: the first or last slide, which is this one
    if (done) e.preventDefault();
  }

  /** F: the frame's slide fullscreen (the course page's iframe must allow it: allow="fullscreen"). */
  private toggleFullscreen(): void {
    if (document.fullscreenElement) void document.exitFullscreen().catch(() => undefined);
    else void this.el.requestFullscreen?.().catch(() => undefined);
  }

  private openHelp(): void {
    this.help = helpOverlay(this.el, () => {
      this.help = null;
    });
    this.dispatch('showhelp');
  }

  private closeHelp(): void {
    this.help?.close();
  }

  private dispatch(type: string, data: Record<string, unknown> = {}): void {
    this.el.dispatchEvent(Object.assign(new Event(type, { bubbles: true, cancelable: true }), data));
  }
}
