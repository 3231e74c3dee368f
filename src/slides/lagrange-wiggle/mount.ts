import { equallySpaced, lagrange, naturalSplineGraph, runge, rungeFit, type RungeFit } from '../../math';
import { Dots } from '../../scene/marks/dots';
import { Plot } from '../../scene/plot/plot';
import { Polyline } from '../../scene/marks/polyline';
import { tex } from '../../scene/formula/formula';
import { color } from '../../scene/theme';
import { slider } from '../kit/controls';
import { el, para, row, split } from '../kit/layout';
import { predict } from '../kit/predict';
import { WorldLabel } from '../kit/world-label';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import { lagrangeDegree } from './exercise';
import { exercise } from '../kit/exercise/panel';
import './style.css';
import txt from './demo-text';

const SAMPLES = 400;
const Y: readonly [number, number] = [-1.5, 2];
const xsDense = Array.from({ length: SAMPLES + 1 }, (_, i) => -1 + (2 * i) / SAMPLES);
/** Inside the chart: an error bar never runs off it (at n = 12 it would read as an asymptote). */
const clampY = (v: number): number => Math.max(Y[0], Math.min(Y[1], v));
/** The lecture's figure: P2, P4, P6, P8 side by side. */
const MULTIPLES = [2, 4, 6, 8] as const;

const GUESSES = txt.guesses;
const WHERE = txt.where;

/** The answer at degree n, in words, from rungeFit: where P_n's worst error is, and how it compares. */
export function wiggleAnswer(f: RungeFit): string {
  const at = f.region === 'peak' ? 'x = 0' : `x = ±${Math.abs(f.lagrange.x).toFixed(2)}`;
  const head = txt.wrongAt(f.n, WHERE[f.region], at, f.lagrange.error);
  return f.ratio < 1.3
    ? txt.noWiggle(head, f.spline.error, f.n + 1)
    : txt.wiggle(head, Math.round(f.ratio), f.spline.error);
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const panels = row(main);
  const smalls = row(main, 'wiggle-multiples');
  const opts = {
    x: [-1, 1] as const,
    y: Y,
    xLabel: 'x',
    yLabel: 'y',
    yTicks: [-1, 0, 1, 2],
    xTicks: [-1, -0.5, 0, 0.5, 1],
  };
  const left = new Plot(ctx.stage, panels, { ...opts, caption: txt.lagrangeCaption });
  const right = new Plot(ctx.stage, panels, { ...opts, caption: txt.splineCaption });
  const cLag = color('lagrange');
  const cNat = color('natural');
  const cErr = color('hermite'); // the error marks: not the original's near-black
  for (const p of [left, right]) p.fn(txt.original, color('original'), runge, SAMPLES, 3);
  left.data(txt.lagrangeSeries, cLag, [], []);
  right.data(txt.splineSeries, cNat, [], []);

  // Knots as dots; the largest error as a bar from f(x*) to the interpolant, both ± (symmetric), labelled.
  const mk = (plot: Plot) => ({
    dots: new Dots({ capacity: 13, size: 14, color: color('key') }),
    bars: [0, 1].map(() => new Polyline({ capacity: 2, width: 5, color: cErr, onTop: true })) as [
      Polyline,
      Polyline,
    ],
    at: new Dots({ capacity: 2, size: 22, color: cErr, ring: 4 }),
    label: new WorldLabel(plot.panel, '', cErr),
  });
  const marks = [mk(left), mk(right)];
  [left, right].forEach((p, i) => p.panel.add(marks[i]!.dots, ...marks[i]!.bars, marks[i]!.at));

  // The small multiples: each degree's polynomial over the bell, its error in the caption.
  const multiples = MULTIPLES.map((n) => {
    const plot = new Plot(ctx.stage, smalls, {
      x: [-1, 1],
      y: Y,
      xLabel: 'x',
      yLabel: '',
      yTicks: [0, 1],
      xTicks: [-1, 0, 1],
      legend: false,
      caption: `P${n}`,
    });
    plot.fn('f', color('original'), runge, 200, 2);
    const knots = equallySpaced(n);
    const P = lagrange(
      knots,
      knots.map((k) => [runge(k)]),
    );
    const ys = Float64Array.from(xsDense, (x) => clampY(P(x)[0]!));
    return { n, plot, ys, fit: rungeFit(n) };
  });

  // one line (text-style fraction): the side column holds the answer and the exercise at 1920×1080
  el('p', 'wiggle-fn', side).append(tex(side, 'f(x) = 1/(1 + 25x^2)'));
  slider(side, ctx, 'degree', { label: txt.degree, format: (v) => `P${v}` });
  // two lines in the side column: with the answer shown, the exercise under it still fits at 1920×1080
  const question = txt.question;
  const { answer } = predict(side, ctx, {
    question,
    guess: { key: 'guess', legend: txt.prediction, labels: GUESSES },
    verdict: (p) => {
      const f = rungeFit(p.degree);
      return p.guess === ''
        ? txt.theAnswer
        : p.guess === f.region
          ? txt.right(p.degree)
          : txt.notAt(p.degree);
    },
  });
  const lagOut = para(answer, '');
  const closing = para(answer, '', 'wiggle-verdict');
  const ys = new Float64Array(SAMPLES + 1);

  const place = (
    i: number,
    plot: Plot,
    g: (x: number) => number,
    e: { x: number; error: number },
    show: boolean,
  ): void => {
    const m = marks[i]!;
    const xs = [Math.abs(e.x), -Math.abs(e.x)];
    xs.forEach((x, k) => {
      const [wx, wf] = plot.world(x, runge(x));
      const [, wg] = plot.world(x, clampY(g(x)));
      m.bars[k]!.setPoints(show ? [wx, wf, 0, wx, wg, 0] : [], show ? 2 : 0);
    });
    m.at.setPoints(show ? xs.flatMap((x) => plot.world(x, clampY(g(x))).concat(0)) : [], show ? 2 : 0);
    // the label beside the right-hand bar, halfway up it, pulled inside the chart near x = 1
    const x = Math.min(Math.abs(e.x), 0.72);
    m.label.set(
      plot.world(x, (runge(Math.abs(e.x)) + clampY(g(Math.abs(e.x)))) / 2 + 0.25),
      txt.error(e.error, g(e.x) > Y[1] ? 'up' : g(e.x) < Y[0] ? 'down' : ''),
    );
    m.label.setVisible(show);
  };

  const update = (): void => {
    const n = ctx.params.degree;
    const knots = equallySpaced(n);
    const vals = knots.map(runge);
    const P = lagrange(
      knots,
      vals.map((v) => [v]),
    );
    const lag = (x: number): number => P(x)[0]!;
    const nat = naturalSplineGraph(knots, vals);
    const fit = rungeFit(n);
    const revealed = ctx.print || ctx.step >= 1;
    for (let i = 0; i <= SAMPLES; i++) ys[i] = clampY(lag(xsDense[i]!));
    left.data(txt.lagrangeSeries, cLag, revealed ? xsDense : [], revealed ? ys : []);
    for (let i = 0; i <= SAMPLES; i++) ys[i] = nat(xsDense[i]!);
    right.data(txt.splineSeries, cNat, xsDense, ys);
    for (const m of marks) m.dots.setPoints(knots.flatMap((x, i) => [x, vals[i]!, 0]));
    place(0, left, lag, fit.lagrange, revealed);
    place(1, right, nat, fit.spline, true);
    left.panel.setCaption(revealed ? txt.lagrangeError(n, fit.lagrange.error) : txt.lagrangeHidden(n));
    right.panel.setCaption(txt.splineError(fit.spline.error));
    lagOut.textContent = wiggleAnswer(fit);
    closing.textContent = fit.ratio < 1.3 ? txt.notWiggly : txt.tooWiggly;
    for (const m of multiples) {
      m.plot.data(`P${m.n}`, cLag, revealed ? xsDense : [], revealed ? m.ys : [], 3);
      m.plot.panel.setCaption(revealed ? txt.smallError(m.n, m.fit.lagrange.error) : txt.smallHidden(m.n));
      m.plot.panel.describe(
        revealed
          ? txt.describeSmall(m.n, m.fit.lagrange.error, Math.abs(m.fit.lagrange.x))
          : txt.describeSmallHidden(m.n),
      );
    }
    left.panel.describe(
      revealed ? txt.describeLeft(n + 1, wiggleAnswer(fit)) : txt.describeLeftHidden(n + 1, n),
    );
    right.panel.describe(txt.describeRight(n + 1, fit.spline.error));
  };
  exercise(side, ctx, lagrangeDegree);
  ctx.onParams(update);
  ctx.onStep(update);
  update();
}
