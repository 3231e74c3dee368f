import { Clock, type ClockOptions } from './clock';
import { drawFallback } from './fallback-2d';
import { Panel, type PanelOptions } from '../panel/panel';
import type { Box, SharedRenderer } from './renderer';
import type { StageGroup } from './stage-group';
import { coverOf } from '../panel/cover';
import { snapshotPanels } from './snapshot';
import { markDrawn, recordFrameWork } from './stats';
import { onTypeset } from '../formula/typeset';
import { note, stillPicture } from './still-note';
import './stage.css';
import sceneText from '../text';

// The canvas box of a slide's panels lives in cover.ts; kept importable from here.
export { coverOf } from '../panel/cover';

/**
 * Everything one mounted slide draws: its panels, its clock, and the render loop. It draws only
 * when something changed (a drag, a playing clock, a resize): a still slide costs nothing.
 */
export class Stage {
  readonly panels: Panel[] = [];
  readonly clocks: Clock[] = [];
  private readonly frameListeners = new Set<(dt: number) => void>();
  private raf = 0;
  private last = 0;
  /** A redraw was asked for; when false, a frame only checks that no panel moved. */
  private dirty = false;
  /** Each panel's box on screen, read at the start of a frame (one array, refilled: no allocation). */
  private readonly rects: DOMRect[] = [];
  /**
   * The boxes last drawn, as numbers (left, top, width, height per panel), and how many: a panel
   * rewrites its screen rectangle in place (Panel.screenRect), so the stage keeps the values.
   */
  private drawn = new Float64Array(0);
  private drawnCount = -1;
  /** The canvas box of the last draw, rewritten in place (coverOf's `out`). */
  private readonly box: Box = { left: 0, top: 0, width: 0, height: 0 };
  private readonly isFlat = (i: number): boolean => this.panels[i]!.flat;
  private readonly runInput = (f: () => void): void => f();
  private readonly onAnimationFrame = (now: number): void => this.frame(now);
  private frameDt = 0;
  private readonly callFrameListener = (cb: (dt: number) => void): void => cb(this.frameDt);
  private rewarm = false;
  /** Input waiting for the next frame (Panel.defer), the latest per key. */
  private pending = new Map<object, () => void>();
  /** The other map of the pair: a frame runs one while new input collects in the other. */
  private spare = new Map<object, () => void>();
  private disposed = false;
  private readonly offRestore: (() => void) | null;
  /** A late-typeset formula may have moved the panels: redraw them where they are now. */
  private readonly offTypeset = onTypeset(() => this.invalidate());
  private readonly offLost: (() => void) | null;
  private readonly onResize = (): void => this.invalidate();

  constructor(
    private readonly shared: SharedRenderer | null,
    private readonly opts: {
      reducedMotion: boolean;
      print: boolean;
      /** Stages that share the page (the study view): one frame and one draw for all (stage-group.ts). */
      group?: StageGroup;
    },
  ) {
    opts.group?.add(this);
    window.addEventListener('resize', this.onResize);
    this.offRestore =
      shared?.onRestore(() => {
        this.rewarm = true; // a restored context has built no pipeline yet
        for (const p of this.panels) if (!p.flat) stillPicture(p, false);
        this.invalidate();
      }) ?? null;
    // While the context is lost (and if it never comes back) the panels show Canvas 2D pictures
    // of the same buffers, and say why: never a blank panel.
    this.offLost = shared?.onLost(() => this.invalidate()) ?? null;
  }

  /** True when there is a WebGL context to draw with. */
  get available(): boolean {
    return !!this.shared?.renderer;
  }

  panel(parent: HTMLElement, opts: PanelOptions = {}): Panel {
    const p = new Panel(
      parent,
      opts,
      () => this.invalidate(),
      (key, fn) => {
        this.pending.set(key, fn);
        this.invalidate();
      },
    );
    if (!this.available) note(p, 'no-webgl-message', sceneText.noWebgl);
    this.panels.push(p);
    return p;
  }

  clock(opts: ClockOptions = {}): Clock {
    const c = new Clock(opts);
    c.onState(() => this.invalidate());
    this.clocks.push(c);
    if (opts.autoplay && !this.opts.reducedMotion && !this.opts.print) c.play();
    return c;
  }

  /** Called every animation frame while something plays, before drawing. */
  onFrame(cb: (dt: number) => void): () => void {
    this.frameListeners.add(cb);
    return () => this.frameListeners.delete(cb);
  }

  /** Ask for one redraw on the next animation frame. */
  invalidate(): void {
    this.dirty = true;
    this.schedule();
  }

  private schedule(): void {
    if (this.disposed || this.raf) return;
    const g = this.opts.group;
    this.raf = g ? g.requestFrame(this.onAnimationFrame) : requestAnimationFrame(this.onAnimationFrame);
  }

  private frame(now: number): void {
    const t0 = performance.now();
    this.raf = 0;
    // Boxes first, before the clocks and listeners write the DOM (frame-rect.ts).
    const rects = this.readRects();
    if (!this.dirty) {
      // The check after a redraw: the page's layout may have moved a panel since it was read.
      if (!this.sameAsDrawn(rects)) this.drawWith(rects);
      return;
    }
    this.dirty = false;
    if (this.pending.size) {
      // Swap the pair, so that input deferred while these run waits for the next frame.
      const inputs = this.pending;
      this.pending = this.spare;
      this.spare = inputs;
      inputs.forEach(this.runInput);
      inputs.clear();
    }
    const dt = this.last ? (now - this.last) / 1000 : 0;
    let playing = false;
    for (let i = 0; i < this.clocks.length; i++) playing ||= this.clocks[i]!.playing;
    this.last = playing ? now : 0;
    for (let i = 0; i < this.clocks.length; i++) this.clocks[i]!.advance(dt, now);
    this.frameDt = dt;
    this.frameListeners.forEach(this.callFrameListener);
    this.drawWith(rects);
    if (playing) this.invalidate();
    else this.schedule();
    recordFrameWork(performance.now() - t0);
  }

  /** Draw every panel now. */
  draw(): void {
    this.drawWith(this.readRects());
  }

  /** Every panel's screen rectangle, into the stage's one array. */
  private readRects(): readonly DOMRect[] {
    const n = this.panels.length;
    this.rects.length = n;
    for (let i = 0; i < n; i++) this.rects[i] = this.panels[i]!.screenRect();
    return this.rects;
  }

  private sameAsDrawn(rects: readonly DOMRect[]): boolean {
    if (rects.length !== this.drawnCount) return false;
    const d = this.drawn;
    for (let i = 0; i < rects.length; i++) {
      const r = rects[i]!;
      if (
        r.left !== d[4 * i] ||
        r.top !== d[4 * i + 1] ||
        r.width !== d[4 * i + 2] ||
        r.height !== d[4 * i + 3]
      )
        return false;
    }
    return true;
  }

  private drawWith(rects: readonly DOMRect[]): void {
    if (this.drawn.length < 4 * rects.length) this.drawn = new Float64Array(4 * rects.length);
    for (let i = 0; i < rects.length; i++) {
      const q = rects[i]!;
      this.drawn[4 * i] = q.left;
      this.drawn[4 * i + 1] = q.top;
      this.drawn[4 * i + 2] = q.width;
      this.drawn[4 * i + 3] = q.height;
    }
    this.drawnCount = rects.length;
    const r = this.shared?.renderer;
    if (!r) {
      for (const p of this.panels) drawFallback(p);
      return;
    }
    if (this.shared?.lost) {
      for (const p of this.panels) {
        if (!p.flat) stillPicture(p, true);
        drawFallback(p);
      }
      return;
    }
    for (const p of this.panels) if (p.flat) drawFallback(p);
    if (this.opts.group) return this.opts.group.markDirty(); // the group draws every stage's panels at once
    const box = coverOf(rects, window.innerWidth, window.innerHeight, this.isFlat, this.box);
    this.shared.cover(box);
    if (!box) return;
    for (const p of this.panels) if (!p.flat) p.warm(r, this.rewarm);
    this.rewarm = false;
    r.setScissorTest(false);
    r.setClearColor(0x000000, 0);
    r.clear(true, true, false);
    const bottom = box.top + box.height;
    for (let i = 0; i < this.panels.length; i++) {
      const p = this.panels[i]!;
      const q = rects[i]!;
      if (p.flat) continue;
      if (q.width < 1 || q.height < 1 || q.bottom <= box.top || q.top >= bottom) continue;
      if (q.right <= box.left || q.left >= box.left + box.width) continue;
      p.drawAt(r, q.left - box.left, bottom - q.bottom, q.width, q.height);
    }
    markDrawn();
  }

  /**
   * For print (and the overview's thumbnails): leave a picture of each panel in its box
   * (snapshot.ts). `pixelRatio`: pixels per CSS pixel (print is read up close: 2; a thumbnail needs less).
   */
  snapshot(pixelRatio = 2): void {
    if (!this.shared?.renderer) return;
    snapshotPanels(this.shared, this.panels, pixelRatio);
    this.draw();
  }

  retheme(): void {
    for (const p of this.panels) p.retheme();
    this.invalidate();
  }

  /** Give back every GPU resource and listener; `keepDom` leaves the boxes (print keeps pictures). */
  dispose(keepDom = false): void {
    this.disposed = true;
    const g = this.opts.group;
    if (g) g.cancelFrame(this.onAnimationFrame);
    else if (this.raf) cancelAnimationFrame(this.raf);
    this.raf = 0;
    g?.remove(this);
    window.removeEventListener('resize', this.onResize);
    this.offRestore?.();
    this.offTypeset();
    this.offLost?.();
    for (const c of this.clocks) c.dispose();
    for (const p of this.panels) p.dispose(keepDom);
    this.panels.length = 0;
    this.frameListeners.clear();
    this.pending.clear();
    this.spare.clear();
    // Leave the shared canvas empty for the next slide.
    const r = this.shared?.renderer;
    if (r && !this.shared?.lost && !g) {
      r.setScissorTest(false);
      r.setClearColor(0x000000, 0);
      r.clear();
    }
  }
}
