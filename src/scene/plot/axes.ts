import type { Panel } from '../panel/panel';
import { Polyline } from '../marks/polyline';
import { decades, formatTick, niceTicks, tickLabel } from './ticks';
import { surface } from '../theme';

/** What the axes need of a plot's options (PlotOptions carries them). */
export interface AxesOptions {
  readonly x: readonly [number, number];
  readonly y: readonly [number, number];
  readonly xLabel: string;
  readonly yLabel: string;
  readonly xTicks?: readonly number[];
  readonly yTicks?: readonly number[];
  readonly xTickLabels?: readonly string[];
  readonly yTickLabels?: readonly string[];
  readonly logX?: boolean;
  readonly logY?: boolean;
}

/**
 * A plot's grid, axes, tick labels and axis names: built once on the panel, rebuilt for new ranges
 * (`build` again after the plot's setRange). `tx`/`ty` map a plot value to world (log axes).
 */
export class PlotAxes {
  private readonly grid: Polyline;
  private readonly axes: Polyline;
  private tickEls: HTMLElement[] = [];

  constructor(
    private readonly panel: Panel,
    opts: AxesOptions,
    private readonly tx: (v: number) => number,
    private readonly ty: (v: number) => number,
  ) {
    const colors = surface();
    this.grid = new Polyline({ capacity: 128, width: 1, color: colors.grid });
    this.axes = new Polyline({ capacity: 3, width: 2, color: colors.axis });
    panel.add(this.grid, this.axes);
    const xl = document.createElement('span');
    xl.className = 'axis-label axis-label-x';
    xl.textContent = opts.xLabel;
    const yl = document.createElement('span');
    yl.className = 'axis-label axis-label-y';
    yl.textContent = opts.yLabel;
    panel.overlay.append(xl, yl);
  }

  /** Grid, axes and tick labels for the ranges in `opts`. */
  build(opts: AxesOptions): void {
    const { tx, ty } = this;
    const [x0, x1] = opts.x.map(tx) as [number, number];
    const [y0, y1] = opts.y.map(ty) as [number, number];
    const xt = opts.xTicks ?? (opts.logX ? decades(opts.x) : niceTicks(opts.x[0], opts.x[1]));
    const yt = opts.yTicks ?? (opts.logY ? decades(opts.y) : niceTicks(opts.y[0], opts.y[1]));
    const pts: number[] = [];
    // One polyline for the whole grid: segments joined through NaN-free "pen up" doubles.
    for (const t of xt) pts.push(tx(t), y0, 0, tx(t), y1, 0, tx(t), y0, 0);
    pts.push(x0, y0, 0); // back to the corner along the axis, so no diagonal joins the two sets
    for (const t of yt) pts.push(x0, ty(t), 0, x1, ty(t), 0, x0, ty(t), 0);
    this.grid.setPoints(pts.slice(0, this.grid.capacity * 3));
    this.axes.setPoints([x0, y1, 0, x0, y0, 0, x1, y0, 0]);
    for (const el of this.tickEls) el.remove();
    const xs = xt.map((t, i) =>
      tickLabel(opts.xTickLabels?.[i] ?? formatTick(t), 'x', (tx(t) - x0) / (x1 - x0)),
    );
    const ys = yt.map((t, i) =>
      tickLabel(opts.yTickLabels?.[i] ?? formatTick(t), 'y', 1 - (ty(t) - y0) / (y1 - y0)),
    );
    this.tickEls = [...xs, ...ys];
    this.panel.overlay.prepend(...this.tickEls);
  }
}
