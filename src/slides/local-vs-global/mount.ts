import {
  catmullRomSpline,
  lagrangeCurve,
  movedSamples,
  pointWeights,
  sampleAtU,
  type Curve,
} from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import type { Panel } from '../../scene/panel/panel';
import { Plot } from '../../scene/plot/plot';
import { color, surface, type Scheme } from '../../scene/theme';
import { slider } from '../kit/controls';
import { bullets, el, readout, row, split } from '../kit/layout';
import { predict } from '../kit/predict';
import { beforeChange } from '../kit/before-change';
import { pointHandles } from '../kit/point-handles';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import txt from './demo-text';

/** Dense enough that the highlight dots join up even where the Lagrange curve runs fast. */
const SAMPLES = 1200;
const BOX = { x: [-2.3, 2.3], y: [-1.1, 1.8] } as const; // room above for the Lagrange wiggle
const COUNT = 7;
/** Each point's weight over u (P(u) = Σ wᵢ(u) pᵢ): the same for any positions of the points. */
const WEIGHTS = {
  lagrange: pointWeights(lagrangeCurve, COUNT),
  catmullRom: pointWeights((p) => catmullRomSpline(p), COUNT),
};
/** The weights sampled once for the plots: they never depend on the points. */
const US = Float64Array.from({ length: 241 }, (_, i) => i / 240);
const WEIGHT_VALUES = {
  lagrange: WEIGHTS.lagrange.map((w) => US.map((u) => w.at(u)[0]!)),
  catmullRom: WEIGHTS.catmullRom.map((w) => US.map((u) => w.at(u)[0]!)),
};
/** Where a weight is non-zero, from its samples: [first u, last u] (the support, as the plot shows it). */
function support(w: Curve, samples = 600): [number, number] {
  let lo = NaN;
  let hi = NaN;
  for (let i = 0; i <= samples; i++) {
    const u = i / samples;
    if (w.at(u)[0] !== 0) {
      if (Number.isNaN(lo)) lo = u;
      hi = u;
    }
  }
  return [lo, hi];
}
const GUESSES = txt.guesses;

interface Side {
  name: string;
  panel: Panel;
  make: (p: readonly (readonly number[])[]) => Curve;
  before: CurveLine;
  now: CurveLine;
  moved: Dots;
  out: { set(v: string): void };
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  main.style.paddingBottom = '56px'; // clear of the deck's toolbar
  const panels = row(main);
  panels.style.flex = '1.3'; // the curves first; the weights under them
  const plots = row(main);
  const s = surface();

  // Transient drag feedback: the points at the start of the last change (not a param).
  const last = beforeChange(ctx, 'pts');

  const { answer } = predict(side, ctx, {
    question: txt.question,
    guess: { key: 'guess', legend: txt.prediction, labels: GUESSES },
    verdict: (p) => (p.guess === '' ? txt.verdicts.none : txt.verdicts[p.guess]),
  });
  const answerText = el('p', '', answer);
  const [, crEnd] = support(WEIGHTS.catmullRom[2]!);
  answerText.textContent = txt.answer(crEnd);

  const weightPlot = (scheme: 'lagrange' | 'catmullRom', name: string): Plot => {
    const plot = new Plot(ctx.stage, plots, {
      x: [0, 1],
      y: [-1.3, 1.5],
      xLabel: 'u',
      yLabel: 'w',
      yTicks: [-1, 0, 1],
      xTicks: [0, 0.5, 1],
      legend: false,
      caption: name,
    });
    // every point's weight faint, the chosen point's on top in the scheme's colour (data series:
    // empty until the reveal, so nothing is drawn before it, not even a line at 0)
    WEIGHTS[scheme].forEach((_, i) => plot.data(`w${i + 1}`, s.faint, [], [], 2));
    plot.data('focus', color(scheme), [], [], 5);
    return plot;
  };
  const weightPlots = [
    weightPlot('lagrange', txt.lagrangeWeights),
    weightPlot('catmullRom', txt.catmullRomWeights),
  ];

  const build = (name: string, scheme: Scheme, make: Side['make']): Side => {
    const panel = ctx.stage.panel(panels, { bounds: BOX, caption: name });
    const c = color(scheme);
    const beforeLine = new CurveLine(400, { width: 3, color: s.faint, opacity: 0.9 });
    const now = new CurveLine(400, { width: 4, color: c });
    const moved = new Dots({ capacity: SAMPLES, size: 13, color: c });
    panel.add(beforeLine, now, moved);
    const out = readout(panel.el, txt.moved);
    return { name, panel, make, before: beforeLine, now, moved, out };
  };
  const sides = [
    build(txt.lagrangeGlobal, 'lagrange', (p) => lagrangeCurve(p)),
    build(txt.catmullRomLocal, 'catmullRom', (p) => catmullRomSpline(p)),
  ];
  pointHandles(
    sides.map((side) => side.panel),
    ctx,
    'pts',
    { min: [-2.2, -1], max: [2.2, 1.7], color: color('key'), onPhase: last.phase },
  );

  slider(side, ctx, 'focus', { label: txt.focus, format: (v) => `p${v}` });
  slider(side, ctx, 'threshold', { label: txt.threshold });
  bullets(side, txt.bullets);

  // A drag resamples only the moving state: the state before it is sampled once per drag.
  const flat = new Float32Array(SAMPLES * 3);
  const now = new Float64Array(SAMPLES * 2);
  const mask = new Uint8Array(SAMPLES);
  const past = sides.map(() => ({ of: null as unknown, samples: new Float64Array(SAMPLES * 2) }));
  const update = (): void => {
    const p = ctx.params;
    const before = last.before;
    sides.forEach((side, si) => {
      const old = past[si]!;
      if (old.of !== before) {
        const a = side.make(before);
        side.before.setCurve(a);
        sampleAtU(a, SAMPLES, old.samples);
        old.of = before;
      }
      const b = side.make(p.pts);
      side.now.setCurve(b);
      sampleAtU(b, SAMPLES, now);
      const m = movedSamples(old.samples, now, 2, SAMPLES, p.threshold, mask);
      let k = 0;
      for (let i = 0; i < SAMPLES; i++) {
        if (!m.mask[i]) continue;
        flat[3 * k] = now[2 * i]!;
        flat[3 * k + 1] = now[2 * i + 1]!;
        flat[3 * k + 2] = 0;
        k++;
      }
      side.moved.setPoints(flat, k);
      const pct = Math.round(100 * m.fraction);
      const text = m.max <= p.threshold ? txt.nothingYet : txt.movedValue(pct, m.max);
      side.out.set(text);
      side.panel.describe(txt.describeSide(side.name, text));
      side.panel.invalidate();
    });
  };
  // The weights: drawn from the reveal on (before it they would give the answer away).
  const drawWeights = (): void => {
    const shown = ctx.print || ctx.step >= 1;
    const k = ctx.params.focus - 1;
    weightPlots.forEach((plot, i) => {
      const ws = i === 0 ? WEIGHTS.lagrange : WEIGHTS.catmullRom;
      const sc = i === 0 ? 'lagrange' : 'catmullRom';
      ws.forEach((_, j) =>
        plot.data(`w${j + 1}`, s.faint, shown ? US : [], shown ? WEIGHT_VALUES[sc][j]! : [], 2),
      );
      plot.data('focus', color(sc), shown ? US : [], shown ? WEIGHT_VALUES[sc][k]! : [], 5);
      const [a, b] = support(ws[k]!);
      plot.panel.setCaption(shown ? txt.weightCaption(i === 0, k + 1) : txt.revealFirst);
      plot.panel.describe(shown ? txt.describeWeights(i === 0, k + 1, a, b) : txt.weightsHidden);
    });
  };
  ctx.onParams(update);
  ctx.onParams(drawWeights);
  ctx.onStep(drawWeights);
  update();
  drawWeights();
}
