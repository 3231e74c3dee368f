import { accelerationJumps, parabolicEase, type ParabolicEase } from '../../math';
import { Formula, num as texNum, tex } from '../../scene/formula/formula';
import { Polyline } from '../../scene/marks/polyline';
import { color } from '../../scene/theme';
import { clockBar } from '../kit/clock-bar';
import { predict } from '../kit/predict';
import { AccelerationPlot } from '../kit/accel-plot';
import { scrubPlot } from '../kit/scrub';
import { fmt, quantity, quantityPlot } from '../kit/ease-views';
import { knotHandles } from '../kit/knot-handles';
import { el, row, split } from '../kit/layout';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import { decelTwice } from './exercise';
import { exercise } from '../kit/exercise/panel';
import { copyAs, easingItems } from '../kit/copy-as';
import '../kit/world-label.css'; // builds .world-label labels itself
import './style.css';
import txt from './demo-text';

/** Twice integrated: parabolic, linear, parabolic (v0·t1/2 is the distance covered while accelerating). */
const S_FORMULA = String.raw`s(t) = \begin{cases}
\dfrac{v_0\, t^2}{2 t_1} & t \le t_1 \\[6pt]
\dfrac{v_0\, t_1}{2} + v_0 (t - t_1) & t_1 \le t \le t_2 \\[6pt]
1 - \dfrac{v_0 (1 - t)^2}{2 (1 - t_2)} & t_2 \le t
\end{cases}`;

/** Hatching under the trapezoid (the kit has no fill): one meander, up, along v, down, along the axis. */
const HATCH = 48;

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root, 'wide');
  const c = color('parabolic');
  const clock = ctx.stage.clock({ duration: 3, loop: true, autoplay: true, start: 0.45 });
  const vPlot = quantityPlot(ctx.stage, main, 'v', {
    y: [0, 2.2],
    caption: txt.vCaption,
    legend: false,
  });
  const hatch = new Polyline({ capacity: HATCH * 2 + 2, width: 2, color: c, opacity: 0.35 });
  vPlot.panel.add(hatch);
  const areaLabel = el('span', 'world-label', vPlot.panel.overlay);
  clockBar(main, clock);
  const plots = row(main);
  // The a axis ranges itself: A = v0/t1 grows without bound as t1 → 0.
  const accel = new AccelerationPlot(ctx.stage, plots, {
    y: [-10, 10],
    auto: true,
    caption: txt.aCaption,
  });
  const aPlot = accel.plot;
  const sPlot = quantityPlot(ctx.stage, plots, 's', { caption: 's(t)', legend: false });
  let ease: ParabolicEase = parabolicEase(ctx.params.t1, ctx.params.t2);
  vPlot.fn('v', c, quantity(ease, 'v'), 400);
  accel.set('a', c, ease);
  sPlot.fn('s', c, quantity(ease, 's'));

  new Formula(side, S_FORMULA, true, 'parabolic-s-formula');
  // The lecture's D is signed (D < 0 while slowing down): said in the formula, not in a line of its own.
  tex(side, String.raw`V_1 = V_2 \rightarrow A * t_1 = -D * (1 - t_2),\;\; D < 0`, true);
  const live = new Formula(side, '');
  const v0Live = new Formula(side, '');
  // t1 and t2 are dragged on v(t) (also ← → on a focused knot); sliders too overfilled the column.
  predict(side, ctx, {
    question: txt.question,
    guess: {
      key: 'guess',
      legend: txt.prediction,
      labels: txt.guesses,
    },
    verdict: (p) => {
      const n = accelerationJumps(parabolicEase(p.t1, p.t2)).length;
      const named: Record<number, string> = { 0: 'none', 2: 'two', 4: 'four' };
      const mark = p.guess === '' ? '' : p.guess === named[n] ? txt.right : txt.no;
      const where = n === 4 ? txt.whereFour : txt.whereTwo;
      return txt.answer(mark, n, where);
    },
  });
  ctx.onStep((st) => {
    accel.showLabels(ctx.print || st >= 1);
    update();
  });
  accel.showLabels(ctx.print || ctx.step >= 1);

  knotHandles(vPlot, ctx, ['t1', 't2'], {
    color: c,
    y: (p) => parabolicEase(p.t1, p.t2).v0,
    describe: (key, t) => txt.knotAt(key, fmt(t)),
  });

  const timePlots = [vPlot, aPlot, sPlot];
  const draw = (t: number): void => {
    for (const p of timePlots) p.cursor(t);
  };
  const update = (): void => {
    const { t1, t2 } = ctx.params;
    ease = parabolicEase(t1, t2);
    vPlot.setFn('v', quantity(ease, 'v'));
    const jumps = accel.set('a', c, ease);
    // The count is the prediction's answer: named only once it is revealed.
    aPlot.panel.setCaption(ctx.print || ctx.step >= 1 ? txt.aCaptionJumps(jumps.length) : txt.aHidden);
    aPlot.panel.describe(
      txt.describeAccel(
        jumps.length,
        jumps.map((j) =>
          j.impulse ? txt.velocityJumpsAt(fmt(j.t)) : txt.jumpAt(fmt(j.t), fmt(j.before), fmt(j.after)),
        ),
      ),
    );
    sPlot.setFn('s', quantity(ease, 's'));
    const pts: number[] = [];
    for (let i = 0; i <= HATCH; i++) {
      const [x, y] = vPlot.world(i / HATCH, ease.velocity(i / HATCH));
      if (i % 2 === 0) pts.push(x, 0, 0, x, y, 0);
      else pts.push(x, y, 0, x, 0, 0);
    }
    hatch.setPoints(pts);
    const area = ease.distance(1) - ease.distance(0);
    areaLabel.textContent = txt.area(fmt(area, 3));
    const [fx, fy] = vPlot.panel.toBox(vPlot.world(0.5, ease.v0 / 2));
    areaLabel.style.left = `${fx * 100}%`;
    areaLabel.style.top = `${fy * 100 + 6}%`;
    const D = -ease.D; // the lecture's signed deceleration
    const inf = (v: number): string => (Number.isFinite(v) ? texNum(v, 2) : '\\infty');
    live.set(
      t1 > 0 && t2 < 1
        ? String.raw`${inf(ease.A)} \cdot ${texNum(t1)} = -(${inf(D)}) \cdot ${texNum(1 - t2)} = ${texNum(ease.A * t1, 3)}`
        : String.raw`${t1 === 0 ? 'A = \\infty' : `A = ${inf(ease.A)}`},\; ${t2 === 1 ? 'D = -\\infty' : `D = ${inf(D)}`}\;\text{` +
            txt.texJump +
            `}`,
    );
    v0Live.set(String.raw`v_0 = \frac{2}{1 + ${texNum(t2)} - ${texNum(t1)}} = ${texNum(ease.v0, 3)}`);
    vPlot.panel.describe(
      txt.describe(fmt(ease.A), fmt(t1), fmt(ease.v0, 3), fmt(t2), fmt(ease.D), fmt(area, 3)),
    );
    vPlot.panel.invalidate();
    draw(clock.t);
  };
  for (const p of timePlots) scrubPlot(p, clock);
  clock.onTick(draw);
  exercise(side, ctx, decelTwice);
  copyAs(side, () => easingItems(parabolicEase(ctx.params.t1, ctx.params.t2)));
  ctx.onParams(update);
  update();
}
