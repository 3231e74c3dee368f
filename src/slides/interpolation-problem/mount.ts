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
    caption: 'desired result: Catmull-Rom spline',
  });
  const bad = ctx.stage.panel(panels, {
    bounds: { x: [-2, 2], y: [-1.15, 1.15] },
    caption: 'undesired result',
  });
  const bar = el('div', 'interp-problem-bar', root);
  const clock = ctx.stage.clock({ duration: 5, loop: true, autoplay: true, start: 0.3 });
  clockBar(bar, clock);
  choices(bar, ctx, 'bad', 'Undesired result', {
    linear: 'linear (kinks)',
    lagrange: 'Lagrange, degree 5 (overshoots)',
  });
  // plain words: how far the path goes above the highest key or below the lowest one
  const out = readout(root, 'Overshoot: how far above the highest key or below the lowest the path goes:');
  para(root, 'Which one would an animator want, and what goes wrong in the other?', 'interp-question');
  const answer = bullets(root, ['Need a smooth interpolation with user control']);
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
    label: (i) => `key ${i + 1}`,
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
    bad.setCaption(
      kind === 'linear'
        ? 'undesired result: linear (kinks at every key)'
        : 'undesired result: Lagrange polynomial (overshoots)',
    );
    const [og, ob] = curves.map((c) => overshoot(c, keys));
    out.set(`Catmull-Rom ${og!.toFixed(2)}, ${kind === 'linear' ? 'linear' : 'Lagrange'} ${ob!.toFixed(2)}`);
    good.describe(
      `A smooth Catmull-Rom path through the six keys; it goes at most ${og!.toFixed(2)} above the highest key or below the lowest.`,
    );
    bad.describe(
      kind === 'linear'
        ? 'Straight lines between the six keys: the path kinks at every key, so the object turns abruptly there.'
        : `One degree-5 polynomial through the six keys: between them it goes ${ob!.toFixed(2)} beyond the highest or lowest key.`,
    );
    drawNow();
  };
  clock.onTick(drawNow);
  ctx.onParams(rebuild);
  rebuild();
}
