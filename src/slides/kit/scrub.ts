import { invertMonotone, nearestT, type PositionInto } from '../../math';
import type { Clock } from '../../scene/render/clock';
import { worldToBoxInto } from '../../scene/panel/mapping';
import type { Panel } from '../../scene/panel/panel';
import type { Plot } from '../../scene/plot/plot';
import { pointerDrag } from '../../scene/marks/pointer-drag';
import './scrub.css';
import kitText from './text';

/**
 * Scrub anything (issue 17): the moving object and every plot cursor of a speed slide are sliders of
 * the slide's one clock. Dragging one pauses the clock and seeks it (Clock.seek, which the speaker
 * view mirrors like the clock bar's own scrub); releasing leaves it paused there. Each is focusable
 * (role slider, aria-valuenow = t): ←/→ step t by 0.01 (Shift ×10), Home/End go to 0/1. The deck
 * leaves those keys to a focused slider and turns the slide otherwise (deck/present/keyboard.ts).
 */
export interface Scrubber {
  readonly el: HTMLElement;
  /** Place it again (what it follows changed without the clock moving: a new motion, a new range). */
  place(): void;
  /** Show or hide it with what it moves (a hidden runner). */
  setVisible(v: boolean): void;
  dispose(): void;
}

/** Key steps of t: 0.01 (Shift: 0.1). */
const STEP = 0.01;

/** The shared part: an element on a panel's overlay placed at t, and t from a pointer. */
class TimeSlider implements Scrubber {
  readonly el: HTMLElement;
  private readonly off: (() => void)[] = [];
  private left = '';
  private top = '';
  private aria = '';
  private readonly fxy = new Float64Array(2);
  private visible = true;

  constructor(
    private readonly panel: Panel,
    private readonly clock: Clock,
    className: string,
    label: string,
    /** Where t sits on the (2-D) panel, written into out as fractions of its box (fx, fy; fy NaN: the full height). */
    private readonly box: (t: number, out: Float64Array) => void,
    /** The t under a pointer at client (x, y). */
    private readonly fromClient: (x: number, y: number) => number,
    /** The time's name in the value text ("t* = 0.30" on speed-pipeline). */
    private readonly symbol = 't',
  ) {
    const el = (this.el = document.createElement('div'));
    el.className = `scrub ${className}`;
    el.tabIndex = 0;
    el.setAttribute('role', 'slider');
    el.setAttribute('aria-label', label);
    el.setAttribute('aria-valuemin', '0');
    el.setAttribute('aria-valuemax', '1');
    el.setAttribute('data-prevent-swipe', '');
    panel.overlay.append(el);
    el.addEventListener('pointerdown', this.down);
    el.addEventListener('keydown', this.key);
    this.off.push(
      clock.onTick(() => this.place()),
      clock.onState(() => this.describe()),
      panel.onLayout(() => this.place()),
      panel.own(this),
    );
    this.place();
    this.describe();
  }

  /** Follow the clock: the style only when the place changed, the value only while still. */
  place(): void {
    this.box(this.clock.t, this.fxy);
    const fx = this.fxy[0]!;
    const fy = this.fxy[1]!;
    const ok = this.visible && Number.isFinite(fx) && (Number.isFinite(fy) || Number.isNaN(fy));
    if (this.el.hidden === ok) this.el.hidden = !ok;
    if (!ok) return;
    const left = `${(fx * 100).toFixed(2)}%`;
    if (left !== this.left) this.el.style.left = this.left = left;
    const top = Number.isNaN(fy) ? '' : `${(fy * 100).toFixed(2)}%`;
    if (top !== this.top) this.el.style.top = this.top = top;
    if (!this.clock.playing) this.describe();
  }

  setVisible(v: boolean): void {
    this.visible = v;
    this.place();
  }

  /** aria-valuenow / -valuetext: not on a playing clock's ticks (a screen reader would read each). */
  private describe(): void {
    const t = this.clock.t.toFixed(2);
    if (t === this.aria) return;
    this.aria = t;
    this.el.setAttribute('aria-valuenow', t);
    this.el.setAttribute('aria-valuetext', `${this.symbol} = ${t}`);
  }

  private seek(t: number): void {
    this.clock.pause();
    this.clock.seek(t);
    this.describe();
  }

  private readonly down = (e: PointerEvent): void => {
    // A press on the object or the cursor is not a move: t changes only once the pointer moves.
    let next: [number, number] | null = null;
    const flush = (): void => {
      if (!next) return;
      const [x, y] = next;
      next = null;
      this.seek(this.fromClient(x, y));
    };
    const started = pointerDrag(this.el, e, {
      move: (ev) => {
        ev.preventDefault();
        next = [ev.clientX, ev.clientY];
        this.panel.defer(this, flush); // once a frame, at its start (scene/render/stage.ts)
      },
      end: flush,
    });
    if (started) this.clock.pause();
  };

  private readonly key = (e: KeyboardEvent): void => {
    const step = STEP * (e.shiftKey ? 10 : 1);
    const t = this.clock.t;
    const to: Record<string, number> = {
      ArrowLeft: t - step,
      ArrowDown: t - step,
      ArrowRight: t + step,
      ArrowUp: t + step,
      Home: 0,
      End: 1,
    };
    const next = to[e.key];
    if (next === undefined || e.ctrlKey || e.metaKey || e.altKey) return;
    e.preventDefault();
    e.stopPropagation();
    this.seek(Math.round(next * 1000) / 1000);
  };

  dispose(): void {
    for (const f of this.off.splice(0)) f();
    this.el.removeEventListener('pointerdown', this.down);
    this.el.removeEventListener('keydown', this.key);
    this.el.remove();
  }
}

export interface ScrubPathOptions {
  /** The object's world position at t on this panel (with any offset of its copy of the path). */
  at: PositionInto;
  /** What the slider is called (aria-label). Default "moving object: drag along the path to set t". */
  label?: string;
  /** The time's name in the value text (default 't'). */
  symbol?: string;
}

/**
 * The moving object as a slider of t: drag it along its path (the pointer projected onto the path,
 * the nearest t of the current motion: src/math/easing/nearest-t.ts).
 */
export function scrubPath(panel: Panel, clock: Clock, opts: ScrubPathOptions): Scrubber {
  const p = new Float64Array(3);
  const box = (t: number, out: Float64Array): void => {
    opts.at(t, p);
    worldToBoxInto(panel.shown, p[0]!, p[1]!, out);
  };
  const fromClient = (x: number, y: number): number =>
    nearestT(opts.at, panel.fromClient(x, y), { near: clock.t });
  return new TimeSlider(
    panel,
    clock,
    'scrub-object',
    opts.label ?? kitText.scrubObject,
    box,
    fromClient,
    opts.symbol,
  );
}

export interface ScrubPlotOptions {
  /** The plot's x at time t (default x = t: a plot against t). */
  x?: (t: number) => number;
  /** t at the plot's x (default: t = x clamped to [0, 1]; else the inverse of a non-decreasing `x`). */
  t?: (x: number) => number;
  label?: string;
  /** The time's name in the value text (default 't'). */
  symbol?: string;
}

/** A plot's cursor as a slider of t: drag the vertical line anywhere along its height. */
export function scrubPlot(plot: Plot, clock: Clock, opts: ScrubPlotOptions = {}): Scrubber {
  const xOf = opts.x ?? ((t: number) => t);
  const tOf =
    opts.t ?? (opts.x ? (x: number) => invertMonotone(xOf, x) : (x: number) => Math.min(1, Math.max(0, x)));
  const w = new Float64Array(2);
  const box = (t: number, out: Float64Array): void => {
    plot.worldInto(xOf(t), plot.range.y[0], w);
    worldToBoxInto(plot.panel.shown, w[0]!, w[1]!, out);
    out[1] = NaN;
  };
  const fromClient = (x: number, y: number): number => tOf(plot.xOfWorld(plot.panel.fromClient(x, y)[0]!));
  const name =
    opts.label ??
    kitText.scrubCursor(plot.panel.el.querySelector('figcaption')?.textContent ?? kitText.thePlot);
  return new TimeSlider(plot.panel, clock, 'scrub-cursor', name, box, fromClient, opts.symbol);
}
