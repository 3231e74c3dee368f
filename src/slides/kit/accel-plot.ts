import { accelerationAtRest, accelerationJumps, jumpSize, stepSamples, type AccelerationJump, type SpeedProfile } from '../../math';
import type { Plot } from '../../scene/plot';
import type { Stage } from '../../scene/stage';
import { fmt, quantityPlot } from './ease-views';
import { WorldLabel } from './world-label';
import './accel-plot.css';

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
  /** Where its labels sit, left or right of the step: two eases on one plot label on opposite sides. */
  side: 1 | -1;
}

export interface AccelerationPlotOptions {
  y: [number, number];
  caption?: string;
  legend?: boolean;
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
      caption: opts.caption ?? 'a(t): steps where the acceleration jumps',
      legend: opts.legend ?? false,
    });
  }

  /** Draw (or redraw) ease `name`; `side` puts its jump labels right (1) or left (−1) of each step. */
  set(name: string, color: string, p: SpeedProfile, side: 1 | -1 = 1): readonly AccelerationJump[] {
    const jumps = accelerationJumps(p);
    const { xs, ys } = stepSamples(accelerationAtRest(p), jumps, -REST, 1 + REST, 480);
    // Off the scale, a value is drawn at the edge and its label says the real number.
    const [lo, hi] = this.plot.range.y;
    const clipped = ys.map((y) => Math.max(lo, Math.min(hi, Number.isFinite(y) ? y : 0)));
    this.plot.data(name, color, xs, clipped);
    let track = this.tracks.get(name);
    if (!track) {
      track = { name, color, labels: [], side };
      this.tracks.set(name, track);
    }
    track.side = side;
    this.label(track, jumps);
    return jumps;
  }

  private label(track: Track, jumps: readonly AccelerationJump[]): void {
    const [lo, hi] = this.plot.range.y;
    while (track.labels.length < jumps.length) {
      const l = new WorldLabel(this.plot.panel, '', track.color);
      l.el.classList.add('jump-label');
      track.labels.push(l);
    }
    track.labels.forEach((l, i) => {
      const j = jumps[i];
      const text = j ? (this.opts.label ? this.opts.label(j, track.name) : defaultLabel(j)) : '';
      if (!j || !text) {
        l.setVisible(false);
        return;
      }
      l.setVisible(true);
      const mid = Math.max(lo, Math.min(hi, (j.before + j.after) / 2));
      // Right of a step that starts the motion, left of one that ends it: the label stays inside the plot.
      const right = j.t < 0.5 ? track.side === 1 : track.side === -1;
      l.el.classList.toggle('jump-label-left', !right);
      l.set(this.plot.world(j.t, mid), text);
    });
  }
}

/** "Δa = 4.93", or "v jumps" for an instant start or stop (an infinite acceleration). */
export function defaultLabel(j: AccelerationJump): string {
  if (j.impulse !== 0) return `v jumps ${fmt(Math.abs(j.impulse))}`;
  return `Δa = ${fmt(jumpSize(j))}`;
}
