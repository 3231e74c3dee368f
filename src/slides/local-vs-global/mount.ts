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
const GUESSES = {
  all: 'all of both curves',
  near: 'only the part near p3, in both',
  split: 'all of Lagrange, only near p3 for Catmull-Rom',
};
const VERDICTS: Record<keyof typeof GUESSES | '', string> = {
  '': 'The answer:',
  all: 'Not quite: Catmull-Rom moves only near p3.',
  near: 'Not quite: the Lagrange polynomial moves everywhere.',
  split: 'Right: global on the left, local on the right.',
};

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
    question: 'Drag p3: which part of each curve moves?',
    guess: { key: 'guess', legend: 'Your prediction', labels: GUESSES },
    verdict: (p) => VERDICTS[p.guess],
  });
  const answerText = el('p', '', answer);
  const [, crEnd] = support(WEIGHTS.catmullRom[2]!);
  answerText.textContent = `The weights under the panels say why (P(u) = Σ wᵢ(u) pᵢ): p3's Lagrange weight is non-zero from u = 0 to 1, zero only at the other knots; its Catmull-Rom weight is exactly 0 beyond u = ${crEnd.toFixed(2)}, the four segments around p3.`;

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
    weightPlot('lagrange', 'Lagrange weights over u'),
    weightPlot('catmullRom', 'Catmull-Rom weights over u'),
  ];

  const build = (name: string, scheme: Scheme, make: Side['make']): Side => {
    const panel = ctx.stage.panel(panels, { bounds: BOX, caption: name });
    const c = color(scheme);
    const beforeLine = new CurveLine(400, { width: 3, color: s.faint, opacity: 0.9 });
    const now = new CurveLine(400, { width: 4, color: c });
    const moved = new Dots({ capacity: SAMPLES, size: 13, color: c });
    panel.add(beforeLine, now, moved);
    const out = readout(panel.el, 'Moved:');
    return { name, panel, make, before: beforeLine, now, moved, out };
  };
  const sides = [
    build('Lagrange (global)', 'lagrange', (p) => lagrangeCurve(p)),
    build('Catmull-Rom (local)', 'catmullRom', (p) => catmullRomSpline(p)),
  ];
  pointHandles(
    sides.map((side) => side.panel),
    ctx,
    'pts',
    { min: [-2.2, -1], max: [2.2, 1.7], color: color('key'), onPhase: last.phase },
  );

  slider(side, ctx, 'focus', { label: 'Weight drawn: point', format: (v) => `p${v}` });
  slider(side, ctx, 'threshold', { label: 'Highlight where the curve moved more than' });
  bullets(side, ['Faint: the curve before the drag', 'Thick: the part that moved']);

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
      const text =
        m.max <= p.threshold
          ? 'nothing yet: drag a point'
          : `${pct}% of the curve (equal steps of u), by up to ${m.max.toFixed(2)}`;
      side.out.set(text);
      side.panel.describe(`${side.name} through 7 points. Since the last drag ${text}.`);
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
      plot.panel.setCaption(
        shown
          ? `${i === 0 ? 'Lagrange' : 'Catmull-Rom'}: weight of p${k + 1} (thick)`
          : 'Weights over u: reveal first',
      );
      plot.panel.describe(
        shown
          ? `The weight of each of the 7 points over u; p${k + 1}'s is highlighted and is non-zero for u from ${a.toFixed(2)} to ${b.toFixed(2)}${i === 0 ? ', zero only at the other knots' : ', exactly zero elsewhere'}.`
          : 'The weights are drawn when the answer is revealed.',
      );
    });
  };
  ctx.onParams(update);
  ctx.onParams(drawWeights);
  ctx.onStep(drawWeights);
  update();
  drawWeights();
}
