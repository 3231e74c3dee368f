import { sineLinearEase, type SineLinearEase } from '../../math';
import { Formula, num as texNum } from '../../scene/formula/formula';
import { color } from '../../scene/theme';
import { predict } from '../kit/predict';
import { AccelerationPlot, REST } from '../kit/accel-plot';
import { scrubPlot } from '../kit/scrub';
import { easeChart, fmt, quantity, quantityPlot } from '../kit/ease-views';
import { knotHandles } from '../kit/knot-handles';
import { readout, row, split } from '../kit/layout';
import { WorldLabel } from '../kit/world-label';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import { peakVelocityLimit } from './exercise';
import { exercise } from '../kit/exercise/panel';
import { copyAs, easingItems } from '../kit/copy-as';
import './style.css';
import txt from './demo-text';

// Display style throughout (aligned, not cases, whose cells are text style): the inner fractions
// are typeset at the formula's own size, not at 70 % of it, so they read from the back row.
const FORMULA = String.raw`\begin{aligned}
t \le k_1:&\;\; s(t) = \frac{1}{f}\,k_1\frac{2}{\pi}\left(\sin\left(\frac{t}{k_1}\frac{\pi}{2} - \frac{\pi}{2}\right) + 1\right) \\
k_1 \le t \le k_2:&\;\; s(t) = \frac{1}{f}\left(k_1\frac{2}{\pi} + t - k_1\right) \\
k_2 \le t:&\;\; s(t) = \frac{1}{f}\Big(k_1\frac{2}{\pi} + k_2 - k_1 \\
&\qquad\quad + (1 - k_2)\frac{2}{\pi}\sin\left(\frac{t - k_2}{1 - k_2}\frac{\pi}{2}\right)\Big)
\end{aligned}`;
/** The same three pieces for a narrow column: each condition on a line of its own above its piece. */
const FORMULA_NARROW = String.raw`\begin{aligned}
&t \le k_1: \\
&\quad s(t) = \frac{1}{f}\,k_1\frac{2}{\pi}\left(\sin\left(\frac{t}{k_1}\frac{\pi}{2} - \frac{\pi}{2}\right) + 1\right) \\
&k_1 \le t \le k_2: \\
&\quad s(t) = \frac{1}{f}\left(k_1\frac{2}{\pi} + t - k_1\right) \\
&k_2 \le t: \\
&\quad s(t) = \frac{1}{f}\Big(k_1\frac{2}{\pi} + k_2 - k_1 \\
&\qquad + (1 - k_2)\frac{2}{\pi}\sin\left(\frac{t - k_2}{1 - k_2}\frac{\pi}{2}\right)\Big)
\end{aligned}`;

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root, 'wide');
  const c = color('sine');
  const { runner, clock } = easeChart(ctx, main, txt.caption, c);
  const plots = row(main);
  // A little rest either side of the motion: t = 0 sits inside the plot, clear of the v axis's ticks.
  const x: [number, number] = [-REST, 1 + REST];
  const vPlot = quantityPlot(ctx.stage, plots, 'v', {
    x,
    y: [0, 1.8],
    caption: txt.vCaption,
    legend: false,
  });
  const accel = new AccelerationPlot(ctx.stage, plots, { y: [-12, 12], caption: txt.aCaption });
  const sPlot = quantityPlot(ctx.stage, plots, 's', { x, caption: 's(t)', legend: false });
  let ease: SineLinearEase = sineLinearEase(0.25, 0.7);
  vPlot.fn('v', c, quantity(ease, 'v'), 400);
  sPlot.fn('s', c, quantity(ease, 's'));
  // Where the pieces meet, a(t) passes through 0 without a step: marked, so the absence is seen.
  const joins = [new WorldLabel(accel.plot.panel, 'k1'), new WorldLabel(accel.plot.panel, 'k2')];

  new Formula(side, FORMULA, true, 'ease-formula formula-wide');
  new Formula(side, FORMULA_NARROW, true, 'ease-formula formula-narrow');
  const norm = new Formula(side, '');
  // k1 and k2 are dragged on v(t) (also ↑ ↓ ← → on a focused knot): a pair of sliders too would
  // push the formula out of the column.
  const cruise = readout(side, txt.cruise);
  predict(side, ctx, {
    question: txt.question,
    guess: {
      key: 'guess',
      legend: txt.prediction,
      labels: txt.guesses,
    },
    verdict: (p) => (p.guess === 'smooth' ? txt.right : p.guess === 'jumps' ? txt.no : '') + txt.answer,
  });
  // The caption and the step sizes are the answer: shown from the reveal on.
  const revealed = (st: number): void => {
    accel.showLabels(ctx.print || st >= 1);
    accel.plot.panel.setCaption(ctx.print || st >= 1 ? txt.aCaption : txt.aHidden);
  };
  ctx.onStep(revealed);
  revealed(ctx.step);

  // time only: the height follows from the normalisation
  // When k1 and k2 meet, k2's knot steps down off the plateau so that it cannot hide k1's.
  knotHandles(vPlot, ctx, ['k1', 'k2'], {
    color: c,
    y: (p, key) => 1 / sineLinearEase(p.k1, p.k2).f - (key === 'k2' && p.k2 - p.k1 < 0.08 ? 0.4 : 0),
    describe: (key, t) => txt.knotAt(key, fmt(t)),
  });

  const draw = (t: number): void => {
    runner.draw(t);
    vPlot.cursor(t);
    accel.plot.cursor(t);
    sPlot.cursor(t);
  };
  const update = (): void => {
    const p = ctx.params;
    ease = sineLinearEase(p.k1, p.k2);
    vPlot.setFn('v', quantity(ease, 'v'));
    sPlot.setFn('s', quantity(ease, 's'));
    const jumps = accel.set('a', c, ease);
    joins[0]!.set(accel.plot.world(p.k1, 0));
    // k2's name below the axis, left of the knot: above it sits the label of the jump at t = 1.
    joins[1]!.set(accel.plot.world(p.k2 - 0.06, -0.22 * accel.plot.range.y[1]));
    joins[0]!.setVisible(p.k1 > 0 && p.k1 < 1);
    joins[1]!.setVisible(p.k2 < 1 && p.k2 > 0 && p.k2 - p.k1 > 0.1);
    accel.plot.panel.describe(
      txt.describeAccel(
        jumps.map((j) => (j.impulse ? txt.velocityJumps : txt.by(fmt(Math.abs(j.after - j.before))))),
        fmt(p.k1),
        fmt(p.k2),
      ),
    );
    norm.set(String.raw`f = k_1\frac{2}{\pi} + k_2 - k_1 + (1 - k_2)\frac{2}{\pi} = ${texNum(ease.f, 3)}`);
    cruise.set(txt.cruiseValue(fmt(ease.peakVelocity, 3), fmt(ease.peakAcceleration)));
    runner.setProfile(0, ease, 16);
    const eases = [
      p.k1 > 0 ? txt.easesIn(fmt(p.k1)) : txt.startsAbruptly,
      p.k2 < 1 ? txt.easesOut(fmt(p.k2)) : txt.stopsAbruptly,
    ];
    runner.panel.describe(txt.describe(eases[0]!, fmt(1 / ease.f, 3), eases[1]!, fmt(ease.f, 3)));
    draw(clock.t);
  };
  runner.scrub(clock);
  for (const p of [vPlot, accel.plot, sPlot]) scrubPlot(p, clock);
  clock.onTick(draw);
  exercise(side, ctx, peakVelocityLimit);
  copyAs(side, () => easingItems(sineLinearEase(ctx.params.k1, ctx.params.k2)));
  ctx.onParams(update);
  update();
}
