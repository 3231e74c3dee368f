import { catmullRomSpline, moveAlong, type Curve, type Motion, type SpeedProfile } from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import { Arrow } from '../../scene/marks/arrow';
import type { Clock } from '../../scene/render/clock';
import { clockBar } from './clock-bar';
import type { Panel } from '../../scene/panel/panel';
import { Plot } from '../../scene/plot/plot';
import { CHARACTER, Silhouettes, type Pose2 } from '../../scene/marks/silhouette';
import type { Stage } from '../../scene/render/stage';
import type { ParamSpec } from './schema';
import type { SlideContext } from '../types';
import { surface } from '../../scene/theme';
import { scrubPath, type Scrubber } from './scrub';
import { WorldLabel } from './world-label';
import './ease-views.css';
import kitText from './text';

/**
 * Shared views of the speed-curve slides (constant speed … summary): one fixed path, so that between
 * slides only the speed along it changes, and the s / v / a plots in the lecture's symbols.
 */

/** The path every speed slide runs on (a gentle wave, so two copies fit one above the other). */
const EASE_PATH: readonly (readonly number[])[] = [
  [-1.7, -0.22],
  [-0.85, 0.26],
  [0, -0.2],
  [0.85, 0.26],
  [1.7, -0.22],
];

/** Arrow scales on the path: world units per unit of the ease's v(t) and a(t) (s in whole paths). */
const ARROW_V = 0.3;
const ARROW_A = 0.06;

export interface Runner {
  /** Colour of the marks and the moving object (a scheme colour). */
  color: string;
  /** Where this copy of the path sits (two copies for a side-by-side comparison). */
  offset?: readonly [number, number];
}

/**
 * The path with its spacing chart: marks at equal steps of time (so they bunch where the object is
 * slow) and the moving object, one per runner; all runners read the same t (one clock, lockstep).
 */
export class PathRunner {
  readonly panel: Panel;
  readonly curve: Curve;
  private readonly motions: Motion[] = [];
  private readonly marks: Dots[] = [];
  private readonly movers: Silhouettes[] = [];
  private readonly paths: CurveLine[] = [];
  private readonly buf: Float32Array;
  private readonly offsets: (readonly [number, number])[];
  private readonly at = new Float64Array(2);
  private readonly moverPose: Pose2 = { x: 0, y: 0, angle: 0, scale: 0.2 };
  private readonly profiles: SpeedProfile[] = [];
  private readonly arrows: { v: Arrow; a: Arrow; vLabel: WorldLabel; aLabel: WorldLabel }[] = [];
  private readonly tan = new Float64Array(2);
  private readonly from = [0, 0];
  private readonly tip = [0, 0];
  private readonly atip = [0, 0];
  private readonly scrubbers: Scrubber[] = [];

  constructor(
    stage: Stage,
    parent: HTMLElement,
    opts: {
      caption: string;
      runners: readonly Runner[];
      bounds?: { x: [number, number]; y: [number, number] };
      maxFrames?: number;
      /** Velocity and acceleration (along the path) as arrows on each moving object. */
      arrows?: boolean;
      /** The path's colour (default the faint grey); a grey runner needs a lighter path to stand out. */
      pathColor?: string;
    },
  ) {
    this.panel = stage.panel(parent, {
      bounds: opts.bounds ?? { x: [-1.9, 1.9], y: [-0.6, 0.6] },
      caption: opts.caption,
    });
    this.curve = catmullRomSpline(EASE_PATH);
    const cap = (opts.maxFrames ?? 64) + 1;
    this.buf = new Float32Array(cap * 3);
    this.offsets = opts.runners.map((r) => r.offset ?? [0, 0]);
    for (const [i, r] of opts.runners.entries()) {
      const path = new CurveLine(240, { width: 4, color: opts.pathColor ?? surface().faint, opacity: 0.8 });
      const [dx, dy] = this.offsets[i]!;
      path.position.set(dx, dy, 0); // a copy of the same curve, moved: no second curve to keep in sync
      path.setCurve(this.curve);
      const marks = new Dots({ capacity: cap, size: 14, color: r.color });
      const mover = new Silhouettes(CHARACTER, 1, r.color);
      this.panel.add(path, marks, mover);
      this.paths.push(path);
      this.marks.push(marks);
      this.movers.push(mover);
      if (opts.arrows) {
        const v = new Arrow({ width: 5, color: r.color, onTop: true });
        const a = new Arrow({ width: 5, color: surface().axis, onTop: true });
        this.panel.add(v, a);
        this.arrows.push({
          v,
          a,
          vLabel: new WorldLabel(this.panel, 'v', r.color),
          aLabel: new WorldLabel(this.panel, 'a', surface().axis),
        });
      }
    }
  }

  /**
   * The arrows of runner i at time t: the ease's v(t) along the tangent and its a(t) along the path
   * (the part the ease controls; the turn's centripetal part is left out), at fixed scales so that two
   * runners compare: v = 1 ↦ ARROW_V, a = 1 ↦ ARROW_A world units.
   */
  private drawArrows(i: number, t: number, u: number): void {
    const rig = this.arrows[i];
    const p = this.profiles[i];
    if (!rig || !p) return;
    const [dx, dy] = this.offsets[i]!;
    this.curve.atInto(u, this.at);
    this.curve.derivativeInto(u, 1, this.tan);
    const n = Math.hypot(this.tan[0]!, this.tan[1]!) || 1;
    const tx = this.tan[0]! / n;
    const ty = this.tan[1]! / n;
    const inMotion = t >= 0 && t <= 1;
    const v = inMotion ? p.velocity(t) : 0;
    const a = inMotion ? p.acceleration(t) : 0;
    const x = this.at[0]! + dx;
    const y = this.at[1]! + dy;
    const o = this.from;
    o[0] = x;
    o[1] = y;
    const tip = this.tip;
    tip[0] = x + tx * ARROW_V * v;
    tip[1] = y + ty * ARROW_V * v;
    rig.v.set(o, tip, 0.08);
    rig.vLabel.set(tip);
    rig.vLabel.setVisible(Math.abs(v) > 0.05);
    // The acceleration arrow starts a little below the velocity one, so the two never overlap.
    o[0] = x + ty * 0.09;
    o[1] = y - tx * 0.09;
    const atip = this.atip;
    atip[0] = o[0] + tx * ARROW_A * a;
    atip[1] = o[1] + ty * ARROW_A * a;
    rig.a.set(o, atip, 0.08);
    rig.aLabel.set(atip);
    rig.aLabel.setVisible(Math.abs(a) > 0.2);
  }

  /**
   * Every runner's object as a slider of the clock (kit/scrub.ts): drag it along its path, or focus
   * it and press ←/→. `names` labels them when there are several (e.g. "sine", "parabolic").
   */
  scrub(clock: Clock, names: readonly string[] = []): Scrubber[] {
    for (let i = 0; i < this.offsets.length; i++) {
      const [dx, dy] = this.offsets[i]!;
      const label = names[i] ? kitText.scrubNamedObject(names[i]!) : undefined;
      const at = (t: number, out: Float64Array): void => {
        const m = this.motions[i];
        if (!m) {
          out[0] = out[1] = NaN;
          return;
        }
        m.atInto(t, out);
        out[0] = out[0]! + dx;
        out[1] = out[1]! + dy;
      };
      this.scrubbers.push(scrubPath(this.panel, clock, { at, label }));
    }
    return this.scrubbers;
  }

  /** Total length of the path (world units, read as metres). */
  get length(): number {
    return this.motions[0]?.length ?? 0;
  }

  /** A new speed profile for runner i: rebuild its motion and its marks at `frames` equal time steps. */
  setProfile(i: number, profile: SpeedProfile, frames: number): void {
    const m = moveAlong(this.curve, profile, { samples: 200, method: 'precise' });
    this.motions[i] = m;
    this.profiles[i] = profile;
    const n = Math.min(frames, this.buf.length / 3 - 1);
    const [dx, dy] = this.offsets[i]!;
    for (let k = 0; k <= n; k++) {
      m.atInto(k / n, this.buf, 3 * k);
      this.buf[3 * k] = this.buf[3 * k]! + dx;
      this.buf[3 * k + 1] = this.buf[3 * k + 1]! + dy;
      this.buf[3 * k + 2] = 0;
    }
    this.marks[i]!.setPoints(this.buf, n + 1);
    this.scrubbers[i]?.place(); // the object moved with the motion, the clock did not
    this.panel.invalidate();
  }

  /** Show or hide runner i (its marks and its object; its copy of the path too if it has a lane of its own). */
  setVisible(i: number, v: boolean): void {
    const marks = this.marks[i];
    const mover = this.movers[i];
    if (marks) marks.visible = v;
    if (mover) mover.visible = v;
    const [dx, dy] = this.offsets[i] ?? [0, 0];
    const path = this.paths[i];
    if (path && (dx !== 0 || dy !== 0)) path.visible = v;
    this.scrubbers[i]?.setVisible(v);
    this.panel.invalidate();
  }

  /** Put every runner's object at time t (every tick: through the scratch point and pose, no allocation). */
  draw(t: number): void {
    for (let i = 0; i < this.motions.length; i++) {
      const m = this.motions[i];
      if (!m) continue;
      const u = m.uAt(t);
      this.movers[i]!.setOnCurve(this.curve, u, 0.2, this.offsets[i]);
      this.drawArrows(i, t, u);
    }
    this.panel.invalidate();
  }
}

export type Quantity = 's' | 'v' | 'a';

const Y: Record<Quantity, [number, number]> = { s: [0, 1], v: [0, 2.5], a: [-12, 12] };

/** A plot of s, v or a against t with the lecture's axis names; x and y ranges may be widened. */
export function quantityPlot(
  stage: Stage,
  parent: HTMLElement,
  q: Quantity,
  opts: { x?: [number, number]; y?: [number, number]; caption?: string; legend?: boolean } = {},
): Plot {
  return new Plot(stage, parent, {
    x: opts.x ?? [0, 1],
    y: opts.y ?? Y[q],
    xLabel: 't',
    yLabel: q,
    caption: opts.caption ?? kitText.quantity[q],
    legend: opts.legend,
  });
}

/** The value of a profile's quantity at t (for Plot.fn). */
export function quantity(p: SpeedProfile, q: Quantity): (t: number) => number {
  return q === 's' ? (t) => p.distance(t) : q === 'v' ? (t) => p.velocity(t) : (t) => p.acceleration(t);
}

/** Short fixed-precision numbers for readouts; never "NaN" on screen. */
export function fmt(v: number, digits = 2): string {
  if (v === Infinity) return '∞';
  if (!Number.isFinite(v)) return '—';
  const s = v.toFixed(digits);
  return /^-0\.?0*$/.test(s) ? s.slice(1) : s;
}

/**
 * An ease slide's spacing chart with arrows for v and a, one runner in `color`, and its clock:
 * 3 s, looping, playing from `start`, with the clock bar under the chart.
 */
export function easeChart<S extends ParamSpec>(
  ctx: SlideContext<S>,
  main: HTMLElement,
  caption: string,
  color: string,
  start = 0.3,
): { runner: PathRunner; clock: Clock } {
  const runner = new PathRunner(ctx.stage, main, { caption, runners: [{ color }], arrows: true });
  const clock = ctx.stage.clock({ duration: 3, loop: true, autoplay: true, start });
  clockBar(main, clock);
  return { runner, clock };
}
