import {
  accelerationAtRest,
  accelerationJumps,
  jumpSize,
  stepSamples,
  type AccelerationJump,
  type SpeedProfile,
} from '../../math';
import type { Plot } from '../../scene/plot/plot';
import type { Stage } from '../../scene/render/stage';
import { fmt, quantityPlot } from './ease-views';
import { WorldLabel } from './world-label';
import './accel-plot.css';
import kitText from './text';

/**
 * a(t) of an ease with its jumps drawn as steps and labelled: the plot spans a little rest before
 * t = 0 and after t = 1 (a = 0 there), so the kick at the start is a step on screen, not a line that
 * begins in mid-air. The lecture's case against the sine ease is this picture.
 */

/** How much rest is shown either side of the motion, in units of t. */
export const REST = 0.12;

interface Track {
  name: string;
  color: string;
  labels: WorldLabel[];
  jumps: readonly AccelerationJump[];
  profile: SpeedProfile;
  /** Two eases on one plot: one labels all its steps above, the other below. */
  place: 'above' | 'below' | undefined;
}

export interface AccelerationPlotOptions {
  y: [number, number];
  caption?: string;
  legend?: boolean;
  /** Let the a axis range itself to the eases drawn (±, at least y, at most ±MAX_RANGE). */
  auto?: boolean;
  /** Text of a jump's label; default "Δa = 4.93". Return '' for no label. */
  label?: (j: AccelerationJump, name: string) => string;
}

export class AccelerationPlot {
  readonly plot: Plot;
  private readonly tracks = new Map<string, Track>();
  private readonly opts: AccelerationPlotOptions;

  constructor(stage: Stage, parent: HTMLElement, opts: AccelerationPlotOptions) {
    this.opts = opts;
    this.plot = quantityPlot(stage, parent, 'a', {
      x: [-REST, 1 + REST],
      y: opts.y,
      caption: opts.caption ?? kitText.accel.caption,
      legend: opts.legend ?? false,
    });
  }

  /**
   * Draw (or redraw) ease `name`; `place` forces its labels above or below their steps (two eases
   * on one plot label on opposite sides).
   */
  set(name: string, color: string, p: SpeedProfile, place?: 'above' | 'below'): readonly AccelerationJump[] {
    const jumps = accelerationJumps(p);
    let track = this.tracks.get(name);
    if (!track) {
      track = { name, color, labels: [], jumps, profile: p, place };
      this.tracks.set(name, track);
    }
    Object.assign(track, { jumps, profile: p, place });
    if (this.opts.auto) {
      const peaks = [...this.tracks.values()].map((t) => t.profile.peakAcceleration).filter(Number.isFinite);
      const r = Math.min(MAX_RANGE, niceCeil(Math.max(this.opts.y[1], ...peaks.map((a) => 1.15 * a))));
      if (r !== this.plot.range.y[1]) {
        this.plot.setRange({ y: [-r, r] });
        for (const t of this.tracks.values()) if (t !== track) this.draw(t);
      }
    }
    this.draw(track);
    return jumps;
  }

  /** Show or hide every jump label (predict, then reveal: the sizes are the answer). */
  showLabels(v: boolean): void {
    this.plot.panel.el.classList.toggle('jump-labels-hidden', !v);
  }

  private draw(track: Track): void {
    const { xs, ys } = stepSamples(accelerationAtRest(track.profile), track.jumps, -REST, 1 + REST, 480);
    // Off the scale, a value is drawn at the edge and its label says the real number.
    const [lo, hi] = this.plot.range.y;
    // An instant start or stop (the velocity jumps) is an impulse: a spike to the edge of the plot.
    for (const j of track.jumps) {
      if (j.impulse === 0) continue;
      const i = xs.findIndex((x, k) => x === j.t && xs[k + 1] === j.t);
      if (i >= 0) {
        xs.splice(i + 1, 0, j.t);
        ys.splice(i + 1, 0, j.impulse > 0 ? Infinity : -Infinity);
      }
    }
    const clipped = ys.map((y) => Math.max(lo, Math.min(hi, Number.isNaN(y) ? 0 : y)));
    this.plot.data(track.name, track.color, xs, clipped);
    this.label(track, track.jumps);
  }

  private label(track: Track, jumps: readonly AccelerationJump[]): void {
    const [lo, hi] = this.plot.range.y;
    const pad = 0.06 * (hi - lo);
    while (track.labels.length < jumps.length) {
      const l = new WorldLabel(this.plot.panel, '', track.color);
      l.el.classList.add('jump-label');
      track.labels.push(l);
    }
    // A step up is labelled above its top, a step down below its bottom: two steps close in t
    // (t1 small) go opposite ways, so their labels never meet. Near the plot's ends the label is
    // pinned to its step's side rather than centred on it.
    let prev: { j: AccelerationJump; l: WorldLabel } | null = null;
    track.labels.forEach((l, i) => {
      const j = jumps[i];
      const text = j ? (this.opts.label ? this.opts.label(j, track.name) : defaultLabel(j)) : '';
      if (!j || !text) {
        l.setVisible(false);
        return;
      }
      // Two steps of one size close together (up at 0, down at t1) share one label "±4.76".
      if (
        prev &&
        j.impulse === 0 &&
        prev.j.impulse === 0 &&
        j.t - prev.j.t < MERGE &&
        Math.abs(jumpSize(j) - jumpSize(prev.j)) < 1e-9 * (1 + jumpSize(j))
      ) {
        if (!this.opts.label) {
          const [x0, y0] = prev.l.at as [number, number];
          prev.l.el.classList.remove('jump-label-start', 'jump-label-end');
          prev.l.set([(x0 + this.plot.world(j.t, 0)[0]) / 2, y0], `±${fmt(jumpSize(j))}`);
        }
        l.setVisible(false);
        prev = null;
        return;
      }
      prev = { j, l };
      l.setVisible(true);
      const up = j.impulse !== 0 ? j.impulse > 0 : j.after > j.before;
      let above = track.place ? track.place === 'above' : up;
      const top = Math.max(j.before, j.after);
      const bottom = Math.min(j.before, j.after);
      if (above && top + 3 * pad > hi) above = false;
      else if (!above && bottom - 3 * pad < lo) above = true;
      const y = above ? Math.min(hi, top) + pad : Math.max(lo, bottom) - pad;
      l.el.classList.toggle('jump-label-below', !above);
      l.el.classList.toggle('jump-label-start', j.t <= 0.15);
      l.el.classList.toggle('jump-label-end', j.t >= 0.85);
      l.set(this.plot.world(j.t, Math.max(lo, Math.min(hi, y))), text);
    });
  }
}

/** Steps of one size closer than this in t share a label (a label is about a third of a plot wide). */
const MERGE = 0.4;

/** The largest a axis: beyond it (t1 → 0: A → ∞) the step is drawn at the edge and labelled. */
const MAX_RANGE = 100;

/** The smallest 1, 1.5, 2, 2.5, 3, 4, 5, 6 or 8 × 10ᵏ at or above v: an axis end that reads well. */
export function niceCeil(v: number): number {
  const mag = 10 ** Math.floor(Math.log10(v));
  return [1, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10].map((m) => m * mag).find((x) => x >= v - 1e-9 * mag) ?? 10 * mag;
}

/** The step's signed size, "+4.93" / "−4.76", or "v jumps" for an instant start or stop (a = ∞). */
export function defaultLabel(j: AccelerationJump): string {
  if (j.impulse !== 0) return kitText.accel.vJumps;
  return `${j.after > j.before ? '+' : '−'}${fmt(jumpSize(j))}`;
}
