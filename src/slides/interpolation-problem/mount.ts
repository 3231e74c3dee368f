import { catmullRomSpline, lagrangeCurve, linearSpline, sampleCurve, type Curve } from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { CHARACTER, Silhouettes } from '../../scene/marks/silhouette';
import { color } from '../../scene/theme';
import { clockBar } from '../kit/clock-bar';
import { choices } from '../kit/controls';
import { atStep, bullets, el, para, readout, row } from '../kit/layout';
import { pointHandles } from '../kit/point-handles';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import './style.css';
import txt from './demo-text';

const SAMPLES = 400;
const KEY_BOX = { min: [-1.9, -1], max: [1.9, 1] };
/** How far a curve leaves the band of its keys' heights (0 when it stays within it). */
function overshoot(curve: Curve, keys: readonly (readonly number[])[]): number {
  const ys = keys.map((k) => k[1] ?? 0);
  const lo = Math.min(...ys);
  const hi = Math.max(...ys);
  let worst = 0;
  for (const p of sampleCurve(curve, SAMPLES)) worst = Math.max(worst, (p[1] ?? 0) - hi, lo - (p[1] ?? 0));
  return worst;
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const root = ctx.root;
  root.classList.add('interp-problem');
  const panels = row(root);
  const good = ctx.stage.panel(panels, {
    bounds: { x: [-2, 2], y: [-1.15, 1.15] },
    caption: txt.goodCaption,
  });
  const bad = ctx.stage.panel(panels, {
    bounds: { x: [-2, 2], y: [-1.15, 1.15] },
    caption: 'undesired result',
  });
  const bar = el('div', 'interp-problem-bar', root);
  const clock = ctx.stage.clock({ duration: 5, loop: true, autoplay: true, start: 0.3 });
  clockBar(bar, clock);
  choices(bar, ctx, 'bad', txt.badLegend, txt.badLabels);
  // plain words: how far the path goes above the highest key or below the lowest one
  const out = readout(root, txt.overshoot);
  para(root, txt.question, 'interp-question');
  const answer = bullets(root, txt.answer);
  atStep(ctx, answer, 1);

  const mk = (scheme: 'catmullRom' | 'linear' | 'lagrange'): CurveLine =>
    new CurveLine(SAMPLES, { width: 4, color: color(scheme) });
  const goodLine = mk('catmullRom');
  const badLine = mk('lagrange');
  const goodMover = new Silhouettes(CHARACTER, 1, color('object'));
  const badMover = new Silhouettes(CHARACTER, 1, color('object'));
  good.add(goodLine, goodMover);
  bad.add(badLine, badMover);

  let curves: [Curve, Curve] = [catmullRomSpline(ctx.params.keys), lagrangeCurve(ctx.params.keys)];
  const drawNow = (): void => {
    goodMover.setOnCurve(curves[0], clock.t, 0.22);
    badMover.setOnCurve(curves[1], clock.t, 0.22);
    good.invalidate();
    bad.invalidate();
  };

  pointHandles([good, bad], ctx, 'keys', {
    label: (i) => txt.key(i + 1),
    ...KEY_BOX,
    color: color('key'),
    tag: false,
  });

  const rebuild = (): void => {
    const { keys, bad: kind } = ctx.params;
    curves = [catmullRomSpline(keys), kind === 'linear' ? linearSpline(keys) : lagrangeCurve(keys)];
    goodLine.setCurve(curves[0]);
    badLine.setCurve(curves[1]);
    badLine.setColor(color(kind));
    bad.setCaption(kind === 'linear' ? txt.badCaptionLinear : txt.badCaptionLagrange);
    const [og, ob] = curves.map((c) => overshoot(c, keys));
    out.set(txt.readout(og!, kind === 'linear', ob!));
    good.describe(txt.describeGood(og!));
    bad.describe(kind === 'linear' ? txt.describeLinear : txt.describeLagrange(ob!));
    drawNow();
  };
  clock.onTick(drawNow);
  ctx.onParams(rebuild);
  rebuild();
}
