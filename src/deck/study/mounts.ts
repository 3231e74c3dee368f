import type { SharedRenderer, StageGroup } from '../../scene/host';
import type { ParamSpec, ParamValues } from '../../slides/kit/schema';
import type { Slide } from '../../slides/types';
import { slideToolbar } from '../present/chrome';
import { embedSnippet, formatHash, serializeParams } from '../url/codec';
import { Mounted, type SlideChange } from '../state/mount';
import type { Source } from '../state/state';
import { defaults } from '../state/values';
import deckText from '../text';

/** How far outside the window a demo is mounted (before it scrolls in) and kept (after it scrolled out). */
const NEAR = '60% 0px';
const FAR = '250% 0px';

/**
 * The study view's demos: each slide's demo is mounted as its section comes near the window and
 * given back when it is far away, through the one shared renderer (a StageGroup draws every
 * mounted demo in one pass). A demo scrolled away keeps its state and step for when it comes back.
 */
export class StudyMounts {
  private readonly mounted = new Map<string, Mounted>();
  /** The state and reveal step of each demo not mounted now (from a deep link or from before). */
  private readonly saved = new Map<string, { values: ParamValues<ParamSpec>; step: number }>();
  /** The latest mount asked for per slide: a demo whose chunk arrives after it was sent away is not mounted. */
  private readonly tickets = new Map<string, number>();
  private readonly near: IntersectionObserver;
  private readonly far: IntersectionObserver;
  /** Which demos are on screen: a demo scrolled out of the window holds its playing clocks till it is back. */
  private readonly shown: IntersectionObserver;
  private readonly onScreen = new Set<string>();
  private readonly held = new Map<string, Mounted['stage']['clocks']>();
  private readonly byBody = new Map<Element, Slide<ParamSpec>>();
  /** Every mount and unmount since the page opened (the browser test reads it). */
  readonly log: { mounts: number; unmounts: number } = { mounts: 0, unmounts: 0 };

  constructor(
    private readonly o: {
      slides: readonly Slide<ParamSpec>[];
      bodies: Map<string, HTMLElement>;
      shared: SharedRenderer | null;
      group: StageGroup;
      reducedMotion: boolean;
      announce: (text: string) => void;
      /** A link to `id` in state `query` (Copy link). */
      link: (id: string, query: string) => string;
      onChange: SlideChange;
    },
  ) {
    for (const s of o.slides) this.byBody.set(o.bodies.get(s.id)!, s);
    this.near = new IntersectionObserver((es) => this.seen(es, true), { rootMargin: NEAR });
    this.far = new IntersectionObserver((es) => this.seen(es, false), { rootMargin: FAR });
    this.shown = new IntersectionObserver((es) => {
      for (const e of es) {
        const id = this.byBody.get(e.target)?.id;
        if (!id) continue;
        if (e.isIntersecting) this.onScreen.add(id);
        else this.onScreen.delete(id);
        this.hold(id);
      }
    });
    for (const body of this.byBody.keys()) {
      this.near.observe(body);
      this.far.observe(body);
      this.shown.observe(body);
    }
  }

  /** Mounted demos, in lecture order. */
  ids(): string[] {
    return this.o.slides.filter((s) => this.mounted.has(s.id)).map((s) => s.id);
  }

  get(id: string): Mounted | null {
    return this.mounted.get(id) ?? null;
  }

  /** The state of a section as a permalink query, mounted or not. */
  query(id: string): string {
    const s = this.o.slides.find((x) => x.id === id);
    if (!s) return '';
    const m = this.mounted.get(id);
    const v = m ? m.state.values : this.saved.get(id)?.values;
    return v ? serializeParams(s.params, v) : '';
  }

  /** Give section `id` these values: now if its demo is mounted, else when it is. */
  setValues(id: string, values: ParamValues<ParamSpec>, source: Source): void {
    const m = this.mounted.get(id);
    if (m) m.state.replace(values, source, true);
    else this.saved.set(id, { values, step: this.saved.get(id)?.step ?? 0 });
  }

  /** Mount every demo again in its current state (a theme change: colours are read at mount). */
  remountAll(): void {
    for (const id of [...this.mounted.keys()]) {
      const slide = this.o.slides.find((s) => s.id === id)!;
      this.unmount(slide);
      void this.mount(slide);
    }
  }

  /**
   * Off screen, a demo's playing clocks pause (nobody sees them, and each would redraw every frame);
   * back on screen, the ones that were playing play on.
   */
  private hold(id: string): void {
    const m = this.mounted.get(id);
    if (!m) return;
    if (this.onScreen.has(id)) {
      for (const c of this.held.get(id) ?? []) c.play();
      this.held.delete(id);
    } else if (!this.held.has(id)) {
      const playing = m.stage.clocks.filter((c) => c.playing);
      for (const c of playing) c.pause();
      this.held.set(id, playing);
    }
  }

  private seen(entries: IntersectionObserverEntry[], near: boolean): void {
    for (const e of entries) {
      const slide = this.byBody.get(e.target);
      if (!slide) continue;
      if (near && e.isIntersecting) void this.mount(slide);
      else if (!near && !e.isIntersecting) this.unmount(slide);
    }
  }

  /** Fetch the demo's chunk (once) and mount it with its saved state, unless it was sent away meanwhile. */
  private async mount(slide: Slide<ParamSpec>): Promise<void> {
    if (this.mounted.has(slide.id)) return;
    const ticket = (this.tickets.get(slide.id) ?? 0) + 1;
    this.tickets.set(slide.id, ticket);
    const body = this.o.bodies.get(slide.id)!;
    let mount;
    try {
      mount = await slide.load();
    } catch (err) {
      console.error("a slide's demo could not be loaded", err);
      const p = document.createElement('p');
      p.className = 'mount-error';
      p.textContent = deckText.demoLoadFailed;
      body.replaceChildren(p);
      return;
    }
    if (this.tickets.get(slide.id) !== ticket || this.mounted.has(slide.id)) return;
    const saved = this.saved.get(slide.id);
    this.saved.delete(slide.id);
    let m: Mounted | null = null;
    m = new Mounted(slide, mount, body, {
      shared: this.o.shared,
      group: this.o.group,
      initial: saved?.values ?? defaults(slide.params),
      print: false,
      embed: false,
      reducedMotion: this.o.reducedMotion,
      step: saved?.step ?? 0,
      requestStep: (step) => m?.setStep(Math.max(0, Math.min(slide.steps ?? 0, step))),
      href: (id) => formatHash(id, ''),
      announce: this.o.announce,
      onChange: (values, source, committed) => this.o.onChange(slide, values, source, committed),
    });
    const mm = m;
    body.append(
      slideToolbar(false, {
        reset: () => mm.state.reset(),
        link: () => this.o.link(slide.id, this.query(slide.id)),
        embedCode: () => embedSnippet(location.href, slide.id, this.query(slide.id), slide.title),
        fullLecture: () => this.o.link(slide.id, this.query(slide.id)),
      }),
    );
    // A demo's own h1 (the title slide's) is the deck's page title; here the page has its h1 and
    // the section its h2, so it is shown as it is but is not another heading.
    for (const h of body.querySelectorAll('h1')) h.setAttribute('role', 'none');
    body.style.minHeight = '';
    body.dataset.mounted = '1';
    this.mounted.set(slide.id, m);
    this.log.mounts++;
    this.hold(slide.id);
  }

  /** Give the demo back, keeping its state and step, and the section's height (the page must not jump). */
  private unmount(slide: Slide<ParamSpec>): void {
    this.tickets.set(slide.id, (this.tickets.get(slide.id) ?? 0) + 1);
    const m = this.mounted.get(slide.id);
    if (!m) return;
    this.saved.set(slide.id, { values: m.state.values, step: m.currentStep });
    this.held.delete(slide.id);
    const body = this.o.bodies.get(slide.id)!;
    body.style.minHeight = `${body.offsetHeight}px`;
    m.dispose();
    delete body.dataset.mounted;
    this.mounted.delete(slide.id);
    this.log.unmounts++;
  }

  dispose(): void {
    this.near.disconnect();
    this.far.disconnect();
    this.shown.disconnect();
    for (const m of this.mounted.values()) m.dispose();
    this.mounted.clear();
  }
}
