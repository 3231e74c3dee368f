import type { Panel } from '../panel/panel';
import type { SharedRenderer } from './renderer';
import { markDrawn, recordFrameWork } from './stats';

/**
 * Several stages on one scrolling page (the study view) drawn through the one shared renderer.
 * A lone stage covers the canvas over its own panels and clears it; two such stages would take the
 * canvas from each other every frame. In a group the stages run in one animation frame (the
 * group's), and after all of them have run, every panel of every stage is drawn in one pass into a
 * canvas over the window. Scrolling moves every panel, so a scroll redraws the group.
 *
 * The canvas covers the window here, not the box around the panels: while the page scrolls that
 * box changes size every frame, and each change reallocates the canvas's backing store.
 */
export class StageGroup {
  private readonly members = new Set<{ readonly panels: readonly Panel[] }>();
  private callbacks = new Set<FrameRequestCallback>();
  private spare = new Set<FrameRequestCallback>();
  private raf = 0;
  private inFrame = false;
  private dirty = false;
  private rewarm = false;
  private readonly box = { left: 0, top: 0, width: 0, height: 0 };
  private readonly offRestore: (() => void) | null;
  private readonly onMove = (): void => this.markDirty();
  private readonly onAnimationFrame = (now: number): void => this.frame(now);
  private readonly runCallback = (cb: FrameRequestCallback): void => cb(this.now);
  private now = 0;

  constructor(private readonly shared: SharedRenderer | null) {
    window.addEventListener('scroll', this.onMove, { passive: true });
    window.addEventListener('resize', this.onMove);
    this.offRestore =
      shared?.onRestore(() => {
        this.rewarm = true;
        this.markDirty();
      }) ?? null;
  }

  /** How many stages draw through the group now (the study view's mounted demos). */
  get size(): number {
    return this.members.size;
  }

  add(stage: { readonly panels: readonly Panel[] }): void {
    this.members.add(stage);
  }

  /** A stage left: what it drew goes with the next draw. */
  remove(stage: { readonly panels: readonly Panel[] }): void {
    if (this.members.delete(stage)) this.markDirty();
  }

  /** The group's stand-in for requestAnimationFrame: `cb` runs in the group's next frame. */
  requestFrame(cb: FrameRequestCallback): number {
    this.callbacks.add(cb);
    this.schedule();
    return 1;
  }

  cancelFrame(cb: FrameRequestCallback): void {
    this.callbacks.delete(cb);
  }

  /** Something on screen changed: draw every panel again at the end of this (or the next) frame. */
  markDirty(): void {
    this.dirty = true;
    if (!this.inFrame) this.schedule();
  }

  private schedule(): void {
    if (!this.raf) this.raf = requestAnimationFrame(this.onAnimationFrame);
  }

  private frame(now: number): void {
    this.raf = 0;
    this.inFrame = true;
    // Swap the pair: a stage that asks for another frame while it runs waits for the next one.
    const run = this.callbacks;
    this.callbacks = this.spare;
    this.spare = run;
    this.now = now;
    try {
      run.forEach(this.runCallback);
    } finally {
      run.clear();
      this.inFrame = false;
    }
    if (this.dirty) {
      const t0 = performance.now();
      this.dirty = false;
      this.draw();
      recordFrameWork(performance.now() - t0);
    }
  }

  /** Every WebGL panel of every stage, at its place on screen, into the canvas over the window. */
  private draw(): void {
    const shared = this.shared;
    const r = shared?.renderer;
    if (!shared || !r || shared.lost) return;
    const w = document.documentElement.clientWidth;
    const h = window.innerHeight;
    let visible = false;
    for (const s of this.members)
      for (const p of s.panels) if (!p.flat && onScreen(p.screenRect(), w, h)) visible = true;
    this.box.width = w;
    this.box.height = h;
    shared.cover(visible ? this.box : null);
    if (!visible) return;
    for (const s of this.members) for (const p of s.panels) if (!p.flat) p.warm(r, this.rewarm);
    this.rewarm = false;
    r.setScissorTest(false);
    r.setClearColor(0x000000, 0);
    r.clear(true, true, false);
    for (const s of this.members)
      for (const p of s.panels) {
        const q = p.screenRect();
        if (!p.flat && onScreen(q, w, h)) p.drawAt(r, q.left, h - q.bottom, q.width, q.height);
      }
    markDrawn();
  }

  dispose(): void {
    if (this.raf) cancelAnimationFrame(this.raf);
    this.raf = 0;
    this.callbacks.clear();
    this.members.clear();
    window.removeEventListener('scroll', this.onMove);
    window.removeEventListener('resize', this.onMove);
    this.offRestore?.();
    this.shared?.cover(null, true);
  }
}

function onScreen(q: DOMRect, w: number, h: number): boolean {
  return q.width >= 1 && q.height >= 1 && q.bottom > 0 && q.top < h && q.right > 0 && q.left < w;
}
