import { peakAcceleration, peakVelocity, sineEase } from '../math';
import { tex } from '../scene/formula';
import { Plot } from '../scene/plot';
import { color } from '../scene/theme';
import { clockBar } from './kit/clock-bar';
import { slider } from './kit/controls';
import { predict } from './kit/predict';
import { AccelerationPlot, REST } from './kit/accel-plot';
import { scrubPlot } from './kit/scrub';
import { fmt, PathRunner, quantity, quantityPlot } from './kit/ease-views';
import { el, readout, row, split } from './kit/layout';
import type slide from './sine-ease';
import type { SlideContext, SlideInstance } from './types';
import { copyAs, easingItems } from './kit/copy-as';
import './sine-ease.css';

const HALF_PI = Math.PI / 2;
/** The angle on the sine piece that time t maps to: α = tπ − π/2. */
function sineAngle(t: number): number {
  return Math.min(1, Math.max(0, t)) * Math.PI - HALF_PI;
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const c = color('sine');
  const runner = new PathRunner(ctx.stage, main, {
    caption: 'Spacing chart of the sine ease',
    runners: [{ color: c }],
    arrows: true,
  });
  const clock = ctx.stage.clock({ duration: 3, loop: true, autoplay: true, start: 0.3 });
  clockBar(main, clock);
  const plots = row(main);
  // All three plots show a little rest before 0 and after 1: v is continuous there, a is not.
  const x: [number, number] = [-REST, 1 + REST];
  const sPlot = quantityPlot(ctx.stage, plots, 's', { x, caption: 's(t)', legend: false });
  const vPlot = quantityPlot(ctx.stage, plots, 'v', { x, y: [0, 1.8], caption: 'v(t): no jump', legend: false });
  // a(t) with the rest either side: the kick 0 → π²/2 at t = 0 is a step on screen.
  const accel = new AccelerationPlot(ctx.stage, plots, {
    y: [-6, 6],
    caption: 'a(t): two jumps',
    label: () => '+π²/2', // both steps go up: 0 → π²/2 at the start, −π²/2 → 0 at the end
  });
  const aPlot = accel.plot;
  sPlot.fn('s', c, quantity(sineEase, 's'));
  vPlot.fn('v', c, quantity(sineEase, 'v'));
  accel.set('a', c, sineEase);

  tex(side, 's(t) = \\frac{1}{2} \\sin\\left(t\\pi - \\frac{\\pi}{2}\\right) + \\frac{1}{2}, \\quad 0 \\leq t \\leq 1', true);
  const sinBox = el('div', 'sine-ease-piece', side);
  const sinPlot = new Plot(ctx.stage, sinBox, {
    x: [-HALF_PI, HALF_PI],
    y: [-1.1, 1.1],
    xTicks: [-HALF_PI, 0, HALF_PI],
    xTickLabels: ['−π/2', '0', 'π/2'],
    yTicks: [-1, 0, 1],
    xLabel: 'α',
    yLabel: 'sin',
    caption: 'sin(α), −π/2 ≤ α ≤ π/2',
    legend: false,
    // Alone in the side column: drawn in Canvas 2D so that the WebGL canvas need not span the gap.
    flat: true,
  });
  sinPlot.fn('sin α', c, Math.sin, 120);
  const mapping = readout(side, 'Now');
  slider(side, ctx, 'frames', { label: 'Frames (equal time steps)' });
  const peaks = readout(side, 'Peaks');
  // Predict, then reveal: the steps of a(t) are drawn, their sizes are the answer.
  const { answer } = predict(side, ctx, {
    question: 'When is the acceleration largest?',
    guess: { key: 'guess', legend: 'Your prediction', labels: { ends: 'At the very start and end', middle: 'In the middle', never: 'Nowhere: it is smooth' } },
    verdict: (p) =>
      p.guess === 'ends'
        ? 'Yes: a = π²/2 cos(tπ) is largest at t = 0 and 1, and it jumps there from rest: 0 → π²/2 ≈ 4.93.'
        : p.guess === ''
          ? 'At t = 0 and t = 1: a jumps from 0 to π²/2 ≈ 4.93 (and back at the end).'
          : 'No: in the middle a = 0 (v is at its peak). a is largest at t = 0 and 1, where it jumps from 0 to π²/2 ≈ 4.93.',
  });
  answer.append(peaks.el);
  ctx.onStep((st) => accel.showLabels(ctx.print || st >= 1));
  accel.showLabels(ctx.print || ctx.step >= 1);
  peaks.set(`v = ${fmt(peakVelocity(sineEase))} (π/2), |a| = ${fmt(peakAcceleration(sineEase))} (π²/2)`);

  const timePlots = [sPlot, vPlot, aPlot];
  const draw = (t: number): void => {
    runner.draw(t);
    for (const p of timePlots) p.cursor(t);
    const alpha = sineAngle(t);
    sinPlot.cursor(alpha);
    mapping.set(`t = ${fmt(t)} → α = ${fmt(alpha)}, sin α = ${fmt(Math.sin(alpha))} → s = ${fmt(sineEase.distance(t), 3)}`);
  };
  const update = (): void => {
    const n = ctx.params.frames;
    runner.setProfile(0, sineEase, n);
    runner.panel.describe(
      `Sine ease-in/ease-out with ${n} frames: marks bunch at both ends of the path. Velocity rises from 0 to π/2 ≈ 1.57 at t = 0.5 and falls back to 0; ` +
        `acceleration is largest, ±4.93, at the very start and end.`,
    );
    sinPlot.panel.describe('The sine between −π/2 and π/2 rises from −1 to 1; the cursor shows α = tπ − π/2 for the current time.');
    draw(clock.t);
  };
  runner.scrub(clock);
  for (const p of timePlots) scrubPlot(p, clock);
  scrubPlot(sinPlot, clock, { x: sineAngle, label: 'cursor of sin(α) at α = tπ − π/2: drag to set t' });
  clock.onTick(draw);
  copyAs(side, () => easingItems(sineEase));
  ctx.onParams(update);
  update();
}
