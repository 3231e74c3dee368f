import { Color } from 'three';
import type { Panel } from '../panel/panel';
import { PlotAxes } from './axes';
import { PlotCursor } from './cursor';
import { clampFinite, interpolate } from './data';
import { Polyline } from '../marks/polyline';
import type { Stage } from '../render/stage';
import '../panel/panel.css';
import './plot.css';
import sceneText from '../text';

/** The unit square, the axes of every normalised plot (distance–time, speed curves, u against s). */
export const UNIT_SQUARE = { x: [0, 1], y: [0, 1] } as const;

export interface PlotOptions {
  x: readonly [number, number];
  y: readonly [number, number];
  /** Axis names in the lecture's symbols: 'u', 's', 't', 'v', 'a'. */
  xLabel: string;
  yLabel: string;
  xTicks?: readonly number[];
  yTicks?: readonly number[];
  /** Text of each tick (same order as xTicks / yTicks), e.g. '−π/2' where a number would read 1.571. */
  xTickLabels?: readonly string[];
  yTickLabels?: readonly string[];
  /** Logarithmic axes (base 10) for error-against-size plots. */
  logX?: boolean;
  logY?: boolean;
  caption?: string;
  description?: string;
  /** Show the legend with a live readout under the cursor. */
  legend?: boolean;
  className?: string;
  /** Draw with Canvas 2D, outside the shared WebGL canvas (PanelOptions.flat). */
  flat?: boolean;
}

interface Series {
  name: string;
  color: string;
  /** The colour as a number, for the cursor's dot (a CSS string would be parsed on every move). */
  hex: number;
  line: Polyline;
  /** The line's points, xyz, filled in place (capacity fixed at creation like the line's). */
  buf: Float32Array;
  value: (x: number) => number;
  readout: HTMLElement | null;
  /** The readout's last value and text, so that an unchanged reading costs nothing. */
  readValue: number | null;
  readText: string;
  /** A data series' points (Plot.data), kept in place, and how many. */
  xs: Float64Array | null;
  ys: Float64Array | null;
  n: number;
}

/**
 * A function plot on a 2-D panel: axes with ticks and the lecture's symbols, several series with
 * a legend, and a cursor (following the slide's clock) with the values under it read out live.
 */
export class Plot {
  readonly panel: Panel;
  private readonly series: Series[] = [];
  private readonly legendEl: HTMLElement | null;
  private cursorX: number | null = null;
  private readonly cursorMark: PlotCursor;
  private readonly axes: PlotAxes;

  /** The options, copied: setRange changes the ranges of this copy only. */
  private readonly opts: PlotOptions;

  constructor(stage: Stage, parent: HTMLElement, options: PlotOptions) {
    const opts = (this.opts = { ...options });
    const [x0, x1] = opts.x.map((v) => this.tx(v)) as [number, number];
    const [y0, y1] = opts.y.map((v) => this.ty(v)) as [number, number];
    this.panel = stage.panel(parent, {
      kind: '2d',
      aspect: 'stretch',
      bounds: { x: [x0, x1], y: [y0, y1] },
      caption: opts.caption,
      description: opts.description ?? opts.caption ?? sceneText.plotOf(opts.yLabel, opts.xLabel),
      className: `plot${opts.className ? ' ' + opts.className : ''}`,
      flat: opts.flat,
    });
    this.axes = new PlotAxes(
      this.panel,
      opts,
      (v) => this.tx(v),
      (v) => this.ty(v),
    );
    this.axes.build(opts);
    this.cursorMark = new PlotCursor(this.panel);
    if (opts.legend !== false) {
      this.legendEl = document.createElement('ul');
      this.legendEl.className = 'legend';
      this.panel.el.insertBefore(this.legendEl, this.panel.view);
    } else this.legendEl = null;
  }

  /**
   * New ranges for the axes (a v axis that ranges itself): the grid, the ticks and every series are
   * redrawn; ticks given at construction are dropped for the axis that changed.
   */
  setRange(r: { x?: readonly [number, number]; y?: readonly [number, number] }): void {
    const same = (a: readonly number[], b: readonly number[] | undefined): boolean =>
      !b || (a[0] === b[0] && a[1] === b[1]);
    if (same(this.opts.x, r.x) && same(this.opts.y, r.y)) return;
    const o = this.opts as { -readonly [K in keyof PlotOptions]: PlotOptions[K] };
    if (r.x && !same(o.x, r.x)) {
      o.x = r.x;
      o.xTicks = o.xTickLabels = undefined;
    }
    if (r.y && !same(o.y, r.y)) {
      o.y = r.y;
      o.yTicks = o.yTickLabels = undefined;
    }
    this.panel.setBounds({ x: [this.tx(o.x[0]), this.tx(o.x[1])], y: [this.ty(o.y[0]), this.ty(o.y[1])] });
    this.axes.build(o);
    for (const s of this.series) {
      if (s.xs && s.ys) {
        for (let i = 0; i < s.n; i++) {
          s.buf[3 * i] = this.tx(s.xs[i]!);
          s.buf[3 * i + 1] = this.ty(s.ys[i]!);
        }
        s.line.setPoints(s.buf, s.n);
      } else this.redraw(s, s.line.capacity - 1);
    }
    this.updateCursor();
  }

  /** The plot's current ranges. */
  get range(): { x: readonly [number, number]; y: readonly [number, number] } {
    return { x: this.opts.x, y: this.opts.y };
  }

  private tx(v: number): number {
    return this.opts.logX ? Math.log10(Math.max(v, 1e-300)) : v;
  }

  private ty(v: number): number {
    return this.opts.logY ? Math.log10(Math.max(v, 1e-300)) : v;
  }

  /** Add a series drawn from a function of x, sampled at `samples` points. */
  fn(name: string, color: string, f: (x: number) => number, samples = 240, width = 4): void {
    const s = this.addSeries(name, color, samples + 1, width, f);
    this.redraw(s, samples);
  }

  private addSeries(
    name: string,
    color: string,
    capacity: number,
    width: number,
    value: (x: number) => number,
  ): Series {
    const line = new Polyline({ capacity, width, color });
    this.panel.add(line);
    const s: Series = {
      name,
      color,
      hex: new Color(color).getHex(),
      line,
      buf: new Float32Array(line.capacity * 3),
      value,
      readout: this.legendItem(name, color),
      readValue: null,
      readText: '',
      xs: null,
      ys: null,
      n: 0,
    };
    this.series.push(s);
    return s;
  }

  /** Recolour a named series: its line, its cursor dot and its legend swatch. */
  setColor(name: string, color: string): void {
    const s = this.series.find((q) => q.name === name);
    if (!s || s.color === color) return;
    s.color = color;
    s.hex = new Color(color).getHex();
    s.line.setColor(color);
    const sw = s.readout?.parentElement?.querySelector<HTMLElement>('.swatch');
    if (sw) sw.style.background = color;
    this.updateCursor();
  }

  /** Replace the function of a named series (the slide's state changed). */
  setFn(name: string, f: (x: number) => number): void {
    const s = this.series.find((q) => q.name === name);
    if (!s) return;
    s.value = f;
    this.redraw(s, s.line.capacity - 1);
  }

  /** Add or replace a series given as data points (x ascending). */
  data(name: string, color: string, xs: ArrayLike<number>, ys: ArrayLike<number>, width = 4): void {
    const s =
      this.series.find((q) => q.name === name) ??
      this.addSeries(name, color, Math.max(2, xs.length, 512), width, () => NaN);
    const n = Math.min(xs.length, ys.length, s.line.capacity);
    const flat = s.buf;
    if (!s.xs || !s.ys) {
      const X = (s.xs = new Float64Array(s.line.capacity));
      const Y = (s.ys = new Float64Array(s.line.capacity));
      s.value = (x) => interpolate(X, Y, s.n, x);
    }
    for (let i = 0; i < n; i++) {
      s.xs[i] = xs[i]!;
      s.ys[i] = ys[i]!;
      flat[3 * i] = this.tx(xs[i]!);
      flat[3 * i + 1] = this.ty(ys[i]!);
      flat[3 * i + 2] = 0;
    }
    s.n = n;
    s.line.setPoints(flat, n);
    this.panel.invalidate();
    this.updateCursor();
  }

  private redraw(s: Series, samples: number): void {
    const [a, b] = this.opts.x;
    const flat = s.buf; // samples + 1 = the line's capacity, fixed when the series was made
    for (let i = 0; i <= samples; i++) {
      const x = this.opts.logX ? a * (b / a) ** (i / samples) : a + ((b - a) * i) / samples;
      flat[3 * i] = this.tx(x);
      flat[3 * i + 1] = this.ty(clampFinite(s.value(x)));
    }
    s.line.setPoints(flat, samples + 1);
    this.panel.invalidate();
    this.updateCursor();
  }

  private legendItem(name: string, color: string): HTMLElement | null {
    if (!this.legendEl) return null;
    const li = document.createElement('li');
    const sw = document.createElement('span');
    sw.className = 'swatch';
    sw.style.background = color;
    const label = document.createElement('span');
    label.textContent = name;
    const value = document.createElement('output');
    value.className = 'readout';
    li.append(sw, label, value);
    this.legendEl.append(li);
    return value;
  }

  /** Put the cursor at x (null hides it); the legend reads out each series there. */
  cursor(x: number | null, label?: string): void {
    this.cursorX = x;
    if (label !== undefined) this.cursorMark.setText(label);
    this.updateCursor();
  }

  /** Runs on every cursor move (every tick of a playing clock): writes into the plot's own buffers. */
  private updateCursor(): void {
    const x = this.cursorX;
    if (x === null) {
      this.cursorMark.hide();
      for (const s of this.series) this.read(s, null);
    } else {
      const X = this.tx(x);
      this.cursorMark.begin(X);
      for (const s of this.series) {
        const v = s.value(x);
        if (Number.isFinite(v)) this.cursorMark.dot(X, this.ty(v), s.hex);
        this.read(s, v);
      }
      this.cursorMark.end();
    }
    this.panel.invalidate();
  }

  /** The legend's live readout of series s at the cursor (null: no cursor); the DOM only on a change. */
  private read(s: Series, v: number | null): void {
    if (!s.readout || v === s.readValue) return;
    s.readValue = v;
    const text = v !== null && Number.isFinite(v) ? ` = ${v.toFixed(3)}` : '';
    if (text === s.readText) return;
    s.readText = text;
    s.readout.textContent = text;
  }

  /** The plot value → world (for slides adding their own marks to the plot's panel). */
  world(x: number, y: number): [number, number] {
    return [this.tx(x), this.ty(y)];
  }

  /** The plot's x at a world x (a pointer on the plot, through panel.fromClient). */
  xOfWorld(X: number): number {
    return this.opts.logX ? 10 ** X : X;
  }

  /** world() written into `out` at `offset` (x, y), for a mark moved every tick. */
  worldInto<T extends { [i: number]: number }>(x: number, y: number, out: T, offset = 0): T {
    out[offset] = this.tx(x);
    out[offset + 1] = this.ty(y);
    return out;
  }
}
