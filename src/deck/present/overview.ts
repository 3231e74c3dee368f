import { katexReady, type SharedRenderer } from '../../scene/host';
import type { ParamSpec } from '../../slides/kit/schema';
import type { Mount, Slide } from '../../slides/types';
import { formatHash } from '../url/codec';
import { Mounted } from '../state/mount';
import { defaults } from '../state/values';

/** Pixels per slide pixel of a thumbnail's pictures: the overview shows a slide at a fifth of its size or less. */
const THUMB_RATIO = 0.5;

/**
 * The overview's (O) thumbnails: only the slide on screen is live, so every other slide is drawn
 * once into a still copy (its DOM with a picture per panel, made like print's) through the one
 * WebGL context, cached, and shown in its section while the overview is open. The slide on
 * screen gets pictures over its live panels, since the overview hides the canvas.
 */
export class OverviewPictures {
  private readonly cache = new Map<string, Node[]>();
  private run = 0;
  private open = false;

  constructor(
    private readonly o: {
      slides: readonly Slide<ParamSpec>[];
      bodies: Map<string, HTMLElement>;
      shared: SharedRenderer | null;
      current: () => Mounted | null;
    },
  ) {}

  /** The overview opened, or its selection moved to another slide: fill every thumbnail, nearest first. */
  async show(): Promise<void> {
    this.open = true;
    const run = ++this.run;
    this.pictureCurrent();
    await katexReady();
    const here = Math.max(
      0,
      this.o.slides.findIndex((s) => s.id === this.o.current()?.slide.id),
    );
    const order = [...this.o.slides].sort(
      (a, b) => Math.abs(this.o.slides.indexOf(a) - here) - Math.abs(this.o.slides.indexOf(b) - here),
    );
    for (const slide of order) {
      const body = this.o.bodies.get(slide.id);
      if (!body || holdsThumbnail(body)) continue;
      let still = this.cache.get(slide.id);
      if (!still) {
        const mount = await slide.load().catch(() => null);
        if (run !== this.run) return;
        if (!mount) continue;
        // Drawn in one go (mount, lay out, picture, give back): nothing else can reach this body meanwhile.
        if (this.o.current()?.slide.id === slide.id || body.childElementCount) continue;
        still = this.draw(slide, mount, body);
        this.cache.set(slide.id, still);
        await new Promise((r) => requestAnimationFrame(r)); // one slide a frame: the overview stays responsive
        if (run !== this.run) return;
      }
      if (this.o.current()?.slide.id === slide.id || body.childElementCount) continue;
      body.replaceChildren(...still.map((n) => n.cloneNode(true)));
    }
  }

  /**
   * A still copy of `slide` (drawn now if it was not yet), for a picture elsewhere: the speaker
   * view's next slide. Null when it cannot be drawn (its demo did not load, or it is on screen).
   */
  async still(slide: Slide<ParamSpec>): Promise<Node[] | null> {
    let still = this.cache.get(slide.id);
    if (!still) {
      await katexReady();
      const mount = await slide.load().catch(() => null);
      const body = this.o.bodies.get(slide.id);
      if (!mount || !body || this.o.current()?.slide.id === slide.id || body.childElementCount) return null;
      still = this.draw(slide, mount, body);
      this.cache.set(slide.id, still);
      this.o.current()?.stage.invalidate(); // the live slide draws again over what the picture used
    }
    return still.map((n) => n.cloneNode(true));
  }

  /** The overview closed: the thumbnails leave the DOM (the cache keeps them) and the live slide is live again. */
  hide(): void {
    this.open = false;
    this.run++;
    for (const body of this.o.bodies.values()) if (holdsThumbnail(body)) body.replaceChildren();
    this.o
      .current()
      ?.body.querySelectorAll('img.panel-snapshot')
      .forEach((img) => img.remove());
  }

  /** Forget every picture (the theme changed its colours). */
  clear(): void {
    const wasOpen = this.open;
    this.hide();
    this.cache.clear();
    if (wasOpen) void this.show();
  }

  private pictureCurrent(): void {
    const m = this.o.current();
    if (!m || m.body.querySelector('img.panel-snapshot')) return;
    for (const p of m.stage.panels) p.fit();
    m.stage.snapshot(THUMB_RATIO);
  }

  private draw(slide: Slide<ParamSpec>, mount: Mount<ParamSpec>, body: HTMLElement): Node[] {
    const m = new Mounted(slide, mount, body, {
      shared: this.o.shared,
      initial: defaults(slide.params),
      print: false,
      embed: false,
      reducedMotion: true,
      step: 0,
      requestStep: () => undefined,
      href: (id) => formatHash(id, ''),
      announce: () => undefined,
    });
    for (const p of m.stage.panels) p.fit();
    m.stage.snapshot(THUMB_RATIO);
    const still = [...body.childNodes].map((n) => n.cloneNode(true));
    m.dispose();
    // A thumbnail is a picture: nothing in it takes focus or is read out twice.
    for (const n of still) {
      if (!(n instanceof HTMLElement)) continue;
      n.inert = true;
      n.dataset.thumbnail = '';
    }
    return still;
  }
}

function holdsThumbnail(body: HTMLElement): boolean {
  return body.firstElementChild?.hasAttribute('data-thumbnail') ?? false;
}
