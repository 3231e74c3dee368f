import { equallySpaced, lagrange, largestError, naturalSplineGraph, runge } from '../math';
import { Dots } from '../scene/dots';
import { Plot } from '../scene/plot';
import { Polyline } from '../scene/polyline';
import { tex } from '../scene/formula';
import { color } from '../scene/theme';
import { slider } from './kit/controls';
import { atStep, el, para, row, split } from './kit/layout';
import type slide from './lagrange-wiggle';
import type { SlideContext, SlideInstance } from './types';
import { lagrangeDegree } from './exercises/curves';
import { exercise } from './kit/exercise';
import './lagrange-wiggle.css';

const SAMPLES = 400;
const Y: readonly [number, number] = [-1.5, 2];
const xsDense = Array.from({ length: SAMPLES + 1 }, (_, i) => -1 + (2 * i) / SAMPLES);
const clampY = (v: number): number => Math.max(Y[0] - 1, Math.min(Y[1] + 1, v));

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const panels = row(main);
  const opts = { x: [-1, 1] as const, y: Y, xLabel: 'x', yLabel: 'y', yTicks: [-1, 0, 1, 2], xTicks: [-1, -0.5, 0, 0.5, 1] };
  const left = new Plot(ctx.stage, panels, { ...opts, caption: 'Lagrange polynomial' });
  const right = new Plot(ctx.stage, panels, { ...opts, caption: 'Natural cubic spline' });
  const cLag = color('lagrange');
  const cNat = color('natural');
  const cErr = color('key');
  for (const p of [left, right]) p.fn('original 1/(1+25x²)', color('original'), runge, SAMPLES, 3);
  left.data('Lagrange Pₙ', cLag, [], []);
  right.data('natural spline', cNat, [], []);

  // Knots as dots; the largest error as a bar from f(x*) to the interpolant, both ± (symmetric).
  const mk = (): { dots: Dots; bars: [Polyline, Polyline]; at: Dots } => ({
    dots: new Dots({ capacity: 13, size: 14, color: color('key') }),
    bars: [0, 1].map(() => new Polyline({ capacity: 2, width: 5, color: cErr, onTop: true })) as [Polyline, Polyline],
    at: new Dots({ capacity: 2, size: 22, color: cErr, ring: 4 }),
  });
  const marks = [mk(), mk()];
  [left, right].forEach((p, i) => p.panel.add(marks[i]!.dots, ...marks[i]!.bars, marks[i]!.at));

  el('p', 'wiggle-fn', side).append(tex(side, 'f(x) = \\dfrac{1}{1 + 25x^2}'));
  slider(side, ctx, 'degree', { label: 'Degree n (n + 1 equally spaced knots)', format: (v) => `P${v}` });
  const question = para(side, '', 'wiggle-question');
  const natOut = para(side, '');
  const answer = el('div', 'wiggle-answer', side);
  const lagOut = para(answer, '');
  para(answer, 'Too wiggly, and nonlocal: every knot moves the whole polynomial. This method is poor.', 'wiggle-verdict');
  atStep(ctx, answer, 1);
  const ys = new Float64Array(SAMPLES + 1);

  const fmt = (v: number): string => v.toFixed(2);
  const place = (i: number, plot: Plot, g: (x: number) => number, show: boolean): { x: number; error: number; value: number } => {
    const m = marks[i]!;
    const e = largestError(runge, g);
    const xs = [Math.abs(e.x), -Math.abs(e.x)];
    xs.forEach((x, k) => {
      const [wx, wf] = plot.world(x, runge(x));
      const [, wg] = plot.world(x, clampY(g(x)));
      m.bars[k]!.setPoints(show ? [wx, wf, 0, wx, wg, 0] : [], show ? 2 : 0);
    });
    m.at.setPoints(show ? xs.flatMap((x) => [x, clampY(g(x)), 0]) : [], show ? 2 : 0);
    return e;
  };

  const update = (): void => {
    const n = ctx.params.degree;
    const knots = equallySpaced(n);
    const vals = knots.map(runge);
    const P = lagrange(knots, vals.map((v) => [v]));
    const lag = (x: number): number => P(x)[0]!;
    const nat = naturalSplineGraph(knots, vals);
    const revealed = ctx.print || ctx.step >= 1;
    for (let i = 0; i <= SAMPLES; i++) ys[i] = clampY(lag(xsDense[i]!));
    left.data('Lagrange Pₙ', cLag, revealed ? xsDense : [], revealed ? ys : []);
    for (let i = 0; i <= SAMPLES; i++) ys[i] = nat(xsDense[i]!);
    right.data('natural spline', cNat, xsDense, ys);
    for (const m of marks) m.dots.setPoints(knots.flatMap((x, i) => [x, vals[i]!, 0]));
    const eL = place(0, left, lag, revealed);
    const eN = place(1, right, nat, true);
    left.panel.setCaption(revealed ? `Lagrange P${n}: error ${fmt(eL.error)}` : `Lagrange P${n}: ?`);
    right.panel.setCaption(`Natural spline: error ${fmt(eN.error)}`);
    const where = `x = ±${Math.abs(eL.x).toFixed(2)}`;
    const off = eL.value > Y[1] || eL.value < Y[0] ? ' (off the chart)' : '';
    question.textContent = revealed
      ? `Answer: P${n} goes wrong near the ends, in the flat region.`
      : `Predict: the polynomial P${n} passes through the same ${n + 1} knots. Where does it go wrong?`;
    lagOut.textContent = `P${n} reaches ${fmt(eL.value)} near ${where}${off}, where f is ${fmt(runge(eL.x))}: largest error ${fmt(eL.error)}.`;
    natOut.textContent = `The spline's largest error is ${fmt(eN.error)} (near x = ±${Math.abs(eN.x).toFixed(2)}).`;
    left.panel.describe(
      revealed
        ? `${n + 1} equally spaced knots on the bell 1/(1+25x²). P${n} passes through them but swings to ${fmt(eL.value)} near ${where}; largest error ${fmt(eL.error)}.`
        : `${n + 1} equally spaced knots on the bell 1/(1+25x²); the polynomial P${n} is hidden until you predict.`,
    );
    right.panel.describe(
      `The natural cubic spline through the same ${n + 1} knots stays within ${fmt(eN.error)} of the bell.`,
    );
  };
  exercise(side, ctx, lagrangeDegree);
  ctx.onParams(update);
  ctx.onStep(update);
  update();
}
