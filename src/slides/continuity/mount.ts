import {
  c1Partner,
  c2Targets,
  circularArcs,
  continuityAt,
  curvatureCombInto,
  signedCurvatureSamples,
  type Curve,
} from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Formula } from '../../scene/formula/formula';
import { Plot } from '../../scene/plot/plot';
import { Polyline } from '../../scene/marks/polyline';
import { color, surface } from '../../scene/theme';
import { button, slider } from '../kit/controls';
import { el, para, readout, row, split } from '../kit/layout';
import { pointHandles } from '../kit/point-handles';
import { predict } from '../kit/predict';
import { exercise } from '../kit/exercise/panel';
import { continuityC2, CUBIC_A as A, CUBIC_END, cubicPair } from './exercise';
import { WorldLabel } from '../kit/world-label';
import { PRESETS, type Pts } from './slide';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import './style.css';
import txt from './demo-text';

/** Arc length of each circular arc. */
const L = 1.1;
/** Curvature of the first arc. */
const K1 = 1;
/** A dragged point this close to "continuous" snaps there, so each order is reachable. */
const SNAP = 0.08;
/** Teeth per segment: sparse enough to read as a comb. */
const TEETH = 24;
/** Samples per segment of the κ(u) plot. */
const KAPPA_SAMPLES = 120;
/** The κ axis: arcs have |κ| <= 2 (the slider); larger values of the cubics are drawn at the edge. */
const KAPPA_RANGE = 3;

/**
 * Two circular arcs as one Curve over u in [0, 1]: the first ends at the origin heading +x with
 * curvature 1, the second starts at `start` heading `theta` with curvature `k2`. Same length, so
 * equal unit tangents mean equal P′ (C1), and equal curvature then means equal P″ (C2).
 */
const arcPair = (start: readonly number[], theta: number, k2: number): Curve =>
  circularArcs([
    { point: [0, 0], heading: 0, curvature: K1, length: L, anchor: 'end' },
    { point: start, heading: theta, curvature: k2, length: L },
  ]);
/** The arcs of the slide's state; θ within a degree and κ within one slider step count as matching. */
function slideArcs(p: { start: Pts; theta: number; k2: number }): Curve {
  const theta = Math.abs(p.theta) < 1 ? 0 : (p.theta * Math.PI) / 180;
  const k2 = Math.abs(p.k2 - K1) < 0.025 ? K1 : p.k2;
  return arcPair(p.start[0]!, theta, k2);
}
const JUMPS = ['P', 'P′', 'P″'];
/** The order at the joint and the first derivative that jumps, in a few words. */
export function orderText(k: -1 | 0 | 1 | 2, jumps: readonly number[]): string {
  if (k === 2) return txt.allContinuous;
  return txt.jumps(txt.orders[k + 1]!, JUMPS[k + 1]!, jumps[k + 1]!);
}
/** What the answer says to the prediction "C1 or C2?", for the arcs' order k at the reveal. */
export function continuityVerdict(guess: '' | 'C1' | 'C2', k: -1 | 0 | 1 | 2): string {
  const now = k === 2 ? 'C2' : k === 1 ? 'C1' : null;
  if (!now) return txt.verdictOnly(txt.orders[k + 1]!);
  if (!guess) return now === 'C1' ? txt.verdictC1 : txt.verdictC2;
  if (guess === now) return now === 'C1' ? txt.rightC1 : txt.rightC2;
  return now === 'C1' ? txt.wrongC1 : txt.wrongC2;
}
/** Snap b0, b1, b2 to the positions that make the joint C0, C1, C2 when they are close. */
function snapCubic(b: Pts, i: number, q: number[]): Pts {
  const target = [A[3], c1Partner(A[2], A[3]), c2Targets(A[1], A[2], A[3]).p6][i]!;
  const near = Math.hypot(q[0]! - target[0], q[1]! - target[1]) < SNAP;
  return b.map((o, j) => (j === i ? (near ? [...target] : q) : o));
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  main.classList.add('continuity-main');
  const rows = [row(main, 'continuity-row'), row(main, 'continuity-row')];
  const arcs = ctx.stage.panel(rows[0]!, {
    bounds: { x: [-1.3, 1.3], y: [-0.9, 1.3] },
    caption: txt.arcsCaption,
  });
  const cubics = ctx.stage.panel(rows[1]!, {
    bounds: { x: [-2.1, 2.1], y: [-1.85, 1.3] },
    caption: txt.cubicsCaption,
  });
  const plots = rows.map(
    (r, i) =>
      new Plot(ctx.stage, r, {
        x: [0, 1],
        y: [-KAPPA_RANGE, KAPPA_RANGE],
        xLabel: 'u',
        yLabel: 'κ',
        xTicks: [0, 0.5, 1],
        yTicks: [-2, 0, 2],
        legend: false,
        caption: i ? txt.kappaCubics : txt.kappaArcs,
        className: 'continuity-kappa',
      }),
  );

  new Formula(
    side,
    `\\begin{aligned} C^0&: P_1(1) = P_2(0) && \\text{${txt.tex.position}}\\\\ G^1&: P'_2(0) = k\\,P'_1(1),\\ k > 0 && \\text{${txt.tex.direction}}\\\\ C^1&: P'_1(1) = P'_2(0) && \\text{${txt.tex.tangent}}\\\\ C^2&: P''_1(1) = P''_2(0) && \\text{${txt.tex.curvature}} \\end{aligned}`,
    true,
    'continuity-defs',
  );
  para(side, txt.combNote, 'continuity-comb-note');
  const btns = el('div', 'continuity-presets', side);
  for (const k of Object.keys(PRESETS)) {
    const pr = PRESETS[k]!;
    button(btns, k === 'none' ? txt.orders[0]! : k, () =>
      ctx.set({ start: pr.start, theta: pr.theta, k2: pr.k2, b: pr.b }, { commit: true }),
    );
  }
  slider(side, ctx, 'theta', { label: txt.theta, format: (v) => `${v.toFixed(0)}°` });
  slider(side, ctx, 'k2', { label: txt.kappa });
  const arcOut = readout(side, txt.arcs);
  const cubOut = readout(side, txt.cubics);
  predict(side, ctx, {
    question: txt.question,
    guess: { key: 'guess', legend: txt.prediction, labels: txt.guesses },
    verdict: (p) => continuityVerdict(p.guess, continuityAt(slideArcs(p), 0.5, 1e-6).k),
  });
  exercise(side, ctx, continuityC2);

  const s = surface();
  const hues = [
    [color('hermite'), color('natural')],
    [color('bezier'), color('natural')],
  ];
  const views = [arcs, cubics].map((panel, i) => {
    // one comb per segment, in the segment's colour: teeth and the line through their tips
    const teeth = [0, 1].map(
      (j) => new Polyline({ capacity: TEETH * 3, width: 3, color: hues[i]![j]!, opacity: 0.55 }),
    );
    const tips = [0, 1].map((j) => new Polyline({ capacity: TEETH, width: 3, color: hues[i]![j]! }));
    const one = new CurveLine(150, { width: 6, color: hues[i]![0]! });
    const two = new CurveLine(150, { width: 6, color: hues[i]![1]! });
    const poly = new Polyline({ capacity: 7, width: 2, color: s.axis, opacity: 0.6 });
    panel.add(...teeth, ...tips, poly, one, two);
    const plot = plots[i]!;
    const zero = new Polyline({ capacity: 2, width: 2, color: s.axis });
    zero.setPoints([...plot.world(0, 0), 0, ...plot.world(1, 0), 0]);
    plot.panel.add(zero);
    const step = new WorldLabel(plot.panel, '', s.text);
    return {
      panel,
      plot,
      teeth,
      tips,
      one,
      two,
      poly,
      step,
      buf: new Float32Array(2 * TEETH * 9),
      tipBuf: new Float32Array(TEETH * 3),
    };
  });
  pointHandles(arcs, ctx, 'start', {
    label: () => txt.arc2Start,
    min: [-1.3, -0.9],
    max: [1.3, 1.3],
    color: color('natural'),
    step: 1.5 * SNAP, // an arrow key must be able to leave the snap zone
    constrain: (q) => (Math.hypot(q[0]!, q[1]!) < SNAP ? [0, 0] : q),
  });
  pointHandles(cubics, ctx, 'b', {
    label: (i) => `b${i}`,
    min: [-2.1, -1.8],
    max: [2.1, 1.3],
    color: color('natural'),
    step: 1.5 * SNAP,
    rule: (next, i, before) => snapCubic(before as Pts, i, next[i]!) as number[][],
  });

  const show = (i: number, curve: Curve, out: typeof arcOut, what: string): void => {
    const v = views[i]!;
    v.one.setCurveRange(curve, 0, 0.5 - 1e-9);
    v.two.setCurveRange(curve, 0.5, 1);
    // the teeth outside the bend: −κN, a quarter of κ long; segment j's teeth are points [3·TEETH·j, 3·TEETH·(j + 1))
    curvatureCombInto(curve, TEETH, -0.25, v.buf, { layout: 'path' });
    for (let j = 0; j < 2; j++) {
      const part = v.buf.subarray(j * TEETH * 9, (j + 1) * TEETH * 9);
      v.teeth[j]!.setPoints(part, TEETH * 3);
      for (let t = 0; t < TEETH; t++) for (let d = 0; d < 3; d++) v.tipBuf[3 * t + d] = part[9 * t + 3 + d]!;
      v.tips[j]!.setPoints(v.tipBuf, TEETH);
    }
    const { u, kappa } = signedCurvatureSamples(curve, KAPPA_SAMPLES);
    const shown = kappa.map((k) => Math.max(-KAPPA_RANGE, Math.min(KAPPA_RANGE, k)));
    // one series per segment, in its colour; the joint sample is in both (left value, right value)
    const m = KAPPA_SAMPLES + 1;
    v.plot.data(txt.segment1, hues[i]![0]!, u.slice(0, m), shown.slice(0, m), 5);
    v.plot.data(txt.segment2, hues[i]![1]!, u.slice(m), shown.slice(m), 5);
    const c = continuityAt(curve, 0.5, 1e-6);
    const text = orderText(c.k, c.jumps);
    out.set(text);
    // at the reveal, the plot says what its joint shows
    const kl = kappa[KAPPA_SAMPLES]!;
    const kr = kappa[KAPPA_SAMPLES + 1]!;
    const stepped = Math.abs(kr - kl) > 1e-6 * Math.max(1, Math.abs(kl));
    v.step.setVisible(ctx.step >= 1 || ctx.print);
    v.step.set(
      v.plot.world(0.5, Math.min(KAPPA_RANGE - 0.8, Math.max(kl, kr) + 0.6)),
      c.k < 1 ? '' : stepped ? txt.stepC1 : txt.noStepC2,
    );
    v.panel.describe(stepped ? txt.describeStep(what, text, kl, kr) : txt.describeNoStep(what, text));
    v.panel.invalidate();
  };
  const update = (): void => {
    const p = ctx.params;
    show(0, slideArcs(p), arcOut, txt.theArcs);
    views[1]!.poly.setPoints2([...A, ...p.b, CUBIC_END]);
    show(1, cubicPair(p.b), cubOut, txt.theCubics);
  };
  ctx.onParams(update);
  ctx.onStep(update);
  update();
}
