import { arcLength, preciseArcLengthTable, uAtArcLength, type Curve } from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import { Formula, num } from '../../scene/formula/formula';
import { Polyline } from '../../scene/marks/polyline';
import { color, surface } from '../../scene/theme';
import { ARC_BOUNDS, arcCurve, keyHandles, SPEED_MAX, speedPlot } from '../kit/arc-keys';
import { choices, slider } from '../kit/controls';
import { bullets, para, split } from '../kit/layout';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import { segmentLength } from './exercise';
import { exercise } from '../kit/exercise/panel';
import txt from './demo-text';

/** Vertical strokes of the shaded area under |P′(u)|. */
const HATCH = 70;

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  bullets(side, [...txt.bullets]);
  new Formula(side, "\\text{arclength}(u_1, u_2) = \\int_{u_1}^{u_2} \\lvert P'(u) \\rvert \\, du");
  choices(side, ctx, 'problem', txt.problem, txt.problems);
  slider(side, ctx, 'u1', { label: 'u₁' });
  const u2Slider = slider(side, ctx, 'u2', { label: 'u₂' }).parentElement!;
  const sSlider = slider(side, ctx, 's', { label: txt.arcLength }).parentElement!;
  const lines = [para(side, '', 'arc-result'), para(side, '', 'arc-result'), para(side, '', 'arc-result')];
  lines[0]!.style.color = color('uniformS');
  lines[1]!.style.color = color('uniformU');

  const path = ctx.stage.panel(main, {
    bounds: ARC_BOUNDS,
    caption: txt.pathCaption,
  });
  path.el.style.flex = '1.5';
  const plot = speedPlot(ctx.stage, main, txt.plotCaption, false);
  const faint = new CurveLine(300, { width: 4, color: surface().faint });
  const arc = new CurveLine(200, { width: 8, color: color('uniformS') });
  const chord = new Polyline({ capacity: 2, width: 4, color: color('uniformU') });
  const ends = new Dots({ capacity: 3, size: 18 });
  // Under the precise arc and wider: where the guess runs past u₂ (or falls short), the red shows.
  const guessArc = new CurveLine(200, { width: 16, color: color('uniformU'), opacity: 0.45 });
  path.add(faint, guessArc, arc, chord, ends);
  const hatch = new Polyline({ capacity: 4 * HATCH + 4, width: 3, color: color('uniformS'), opacity: 0.35 });
  // The naive guess drawn: on the plot a box of height L (the average speed) over [u₁, u₂], whose
  // area is (u₂ − u₁)·L; on the curve, the stretch from u₁ that long, in the guess's red.
  const guessBox = new Polyline({ capacity: 5, width: 4, color: color('uniformU') });
  plot.panel.add(hatch, guessBox);

  let curve: Curve = arcCurve(ctx.params.keys);
  const speed = (u: number): number => Math.hypot(...curve.derivative(u));
  let plotReady = false;
  const drawBox = (u0: number, u1: number, height: number): void => {
    const [x0, y0] = plot.world(u0, 0);
    const [x1, y1] = plot.world(u1, Math.min(SPEED_MAX, height));
    guessBox.setPoints([x0, y0, 0, x0, y1, 0, x1, y1, 0, x1, y0, 0, x0, y0, 0], 5);
  };

  const update = (): void => {
    const p = ctx.params;
    curve = arcCurve(p.keys);
    faint.setCurve(curve);
    const L = arcLength(curve);
    const inverse = p.problem === 'inverse';
    // display, not hidden: the control's CSS display would override the hidden attribute
    u2Slider.style.display = inverse ? 'none' : '';
    sSlider.style.display = inverse ? '' : 'none';
    const u1 = p.u1;
    let a: number;
    let b: number;
    const P = (u: number): number[] => curve.at(u);
    if (!inverse) {
      [a, b] = u1 <= p.u2 ? [u1, p.u2] : [p.u2, u1];
      const exact = arcLength(curve, a, b);
      const [pa, pb] = [P(a), P(b)];
      const chordLen = Math.hypot(pb[0]! - pa[0]!, pb[1]! - pa[1]!);
      const guess = (b - a) * L;
      chord.setPoints([pa[0]!, pa[1]!, 0, pb[0]!, pb[1]!, 0], 2);
      ends.setPoints([pa[0]!, pa[1]!, 0, pb[0]!, pb[1]!, 0], 2, [color('key'), color('uniformS')]);
      lines[0]!.textContent = txt.precise(a.toFixed(2), b.toFixed(2), num(exact, 3));
      lines[1]!.textContent = txt.chord(num(chordLen, 3), num(exact - chordLen, 3));
      lines[2]!.textContent = txt.uniformGuess(num(guess, 3), num(guess - exact, 3), num(L, 3));
      lines[2]!.style.color = color('uniformU');
      const table = preciseArcLengthTable(curve, 400);
      const from = arcLength(curve, 0, a);
      guessArc.setCurveRange(curve, a, uAtArcLength(table, Math.min(L, from + guess), 'cubic'));
      drawBox(a, b, L);
      path.describe(
        txt.describeLength(a.toFixed(2), b.toFixed(2), num(exact, 3), num(chordLen, 3), num(guess, 3)),
      );
    } else {
      // the precise inverse: a Gauss–Legendre table on the joints, inverted with the cubic du/ds = 1/|P′|
      const table = preciseArcLengthTable(curve, 400);
      const s1 = arcLength(curve, 0, u1);
      const target = Math.min(L, s1 + p.s);
      const exactU = uAtArcLength(table, target, 'cubic');
      const naiveU = Math.min(1, L > 0 ? u1 + p.s / L : u1);
      const naiveLen = arcLength(curve, u1, naiveU);
      [a, b] = [u1, exactU];
      const [pa, pe, pn] = [P(u1), P(exactU), P(naiveU)];
      chord.setPoints([], 0);
      ends.setPoints([pa[0]!, pa[1]!, 0, pe[0]!, pe[1]!, 0, pn[0]!, pn[1]!, 0], 3, [
        color('key'),
        color('uniformS'),
        color('uniformU'),
      ]);
      const past = s1 + p.s > L ? txt.clamped : '';
      lines[0]!.textContent = txt.preciseU2(num(exactU, 3), num(target - s1, 3), past);
      lines[1]!.textContent = txt.naive(num(naiveU, 3), num(naiveLen, 3), num(naiveLen - (target - s1), 3));
      lines[2]!.textContent = txt.naiveBox(num(L, 3));
      lines[2]!.style.color = '';
      guessArc.setCurveRange(curve, u1, naiveU);
      drawBox(u1, naiveU, L);
      path.describe(
        txt.describeInverse(u1.toFixed(2), num(p.s), num(exactU, 3), num(naiveU, 3), num(naiveLen, 3)),
      );
    }
    arc.setCurveRange(curve, a, b);
    const h: number[] = [];
    for (let i = 0; i <= HATCH; i++) {
      const u = a + ((b - a) * i) / HATCH;
      const [x, y] = plot.world(u, Math.min(SPEED_MAX, speed(u)));
      if (i % 2 === 0) h.push(x, 0, 0, x, y, 0);
      else h.push(x, y, 0, x, 0, 0);
    }
    hatch.setPoints(h, 2 * HATCH + 2);
    if (plotReady) plot.setFn('|P′(u)|', speed);
    else {
      // |P′(u)| in the uniform-u red here and on non-uniform-parameterization: one colour, one meaning.
      plot.fn('|P′(u)|', color('uniformU'), speed, 300);
      plotReady = true;
    }
    path.invalidate();
    plot.panel.invalidate();
  };

  keyHandles([path], ctx, 'keys');
  exercise(side, ctx, segmentLength);
  ctx.onParams(update);
  update();
}
