import { peakAcceleration, peakVelocity, sineEase, sketchScore } from '../../math';
import { tex } from '../../scene/formula/formula';
import { Plot } from '../../scene/plot/plot';
import { Polyline } from '../../scene/marks/polyline';
import { color, surface } from '../../scene/theme';
import { slider } from '../kit/controls';
import { predict } from '../kit/predict';
import { AccelerationPlot, REST } from '../kit/accel-plot';
import { scrubPlot } from '../kit/scrub';
import { easeChart, fmt, quantity, quantityPlot } from '../kit/ease-views';
import { el, readout, row, split } from '../kit/layout';
import { pointHandles } from '../kit/point-handles';
import { SKETCH_START, SKETCH_T, sketchGrade } from './slide';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import { copyAs, easingItems } from '../kit/copy-as';
import './style.css';
import txt from './demo-text';

const HALF_PI = Math.PI / 2;
/** The angle on the sine piece that time t maps to: α = tπ − π/2. */
function sineAngle(t: number): number {
  return Math.min(1, Math.max(0, t)) * Math.PI - HALF_PI;
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const c = color('sine');
  const { runner, clock } = easeChart(ctx, main, txt.caption, c);
  const plots = row(main);
  // All three plots show a little rest before 0 and after 1: v is continuous there, a is not.
  const x: [number, number] = [-REST, 1 + REST];
  const sPlot = quantityPlot(ctx.stage, plots, 's', { x, caption: 's(t)', legend: false });
  const vPlot = quantityPlot(ctx.stage, plots, 'v', {
    x,
    y: [0, 1.8],
    caption: txt.vCaption,
    legend: false,
  });
  // a(t) with the rest either side: the kick 0 → π²/2 at t = 0 is a step on screen.
  const accel = new AccelerationPlot(ctx.stage, plots, {
    y: [-6, 6],
    caption: txt.aCaption,
    label: () => '+π²/2', // both steps go up: 0 → π²/2 at the start, −π²/2 → 0 at the end
  });
  const aPlot = accel.plot;
  sPlot.fn('s', c, quantity(sineEase, 's'));
  // The real v(t) is the prediction's answer: drawn only once it is revealed (no points before).
  const vT = Array.from({ length: 301 }, (_, i) => x[0] + ((x[1] - x[0]) * i) / 300);
  const vV = vT.map(quantity(sineEase, 'v'));
  const revealed = (): boolean => ctx.print || ctx.step >= 1;
  // The student's sketch: five points at fixed t, straight lines between them.
  const sketchLine = new Polyline({
    capacity: SKETCH_T.length,
    width: 3,
    color: surface().axis,
    onTop: true,
  });
  vPlot.panel.add(sketchLine);
  const sketchBuf = new Float32Array(SKETCH_T.length * 3);
  const sketchV = (i: number): number => ctx.params.sketch[i]?.[1] ?? SKETCH_START;
  pointHandles(vPlot.panel, ctx, 'sketch', {
    axis: 1,
    min: [-1, 0],
    max: [2, 1.8],
    step: 0.05,
    color: surface().axis,
    tag: false,
    label: (i) => txt.yourV(SKETCH_T[i]!),
    // x is fixed by the slide (a permalink's x is ignored): only v is the student's.
    at: (p, i) => vPlot.world(SKETCH_T[i]!, p.sketch[i]?.[1] ?? SKETCH_START),
    constrain: (q, i) => [SKETCH_T[i]!, Math.min(1.8, Math.max(0, q[1] ?? 0))],
    describe: (q) => `v = ${fmt(q[1] ?? 0)}`,
  });
  accel.set('a', c, sineEase);

  tex(
    side,
    's(t) = \\frac{1}{2} \\sin\\left(t\\pi - \\frac{\\pi}{2}\\right) + \\frac{1}{2}, \\quad 0 \\leq t \\leq 1',
    true,
  );
  const sinBox = el('div', 'sine-ease-piece', side);
  const sinPlot = new Plot(ctx.stage, sinBox, {
    x: [-HALF_PI, HALF_PI],
    y: [-1.1, 1.1],
    xTicks: [-HALF_PI, 0, HALF_PI],
    xTickLabels: ['−π/2', '0', 'π/2'],
    yTicks: [-1, 0, 1],
    xLabel: 'α',
    yLabel: 'sin',
    caption: txt.sinCaption,
    legend: false,
    // Alone in the side column: drawn in Canvas 2D so that the WebGL canvas need not span the gap.
    flat: true,
  });
  sinPlot.fn('sin α', c, Math.sin, 120);
  const mapping = readout(side, txt.now);
  slider(side, ctx, 'frames', { label: txt.frames });
  const peaks = readout(side, txt.peaks);
  // Predict, then reveal: the real v(t) over the sketch, with its score; the steps of a(t) get their sizes.
  const { answer } = predict(side, ctx, {
    question: txt.question,
    verdict: (p) => {
      const pts = SKETCH_T.map((t, i) => [t, p.sketch[i]?.[1] ?? SKETCH_START]);
      const score = sketchScore(pts, (t) => sineEase.velocity(t));
      const rel = score.rms / peakVelocity(sineEase);
      const untouched = pts.every((q) => q[1] === SKETCH_START) ? txt.untouched : '';
      return txt.rms(untouched, fmt(score.rms), fmt(100 * rel, 0), txt.grades[sketchGrade(rel)]);
    },
  });
  el('p', 'sine-sketch-note', answer, txt.note);
  answer.append(peaks.el);
  ctx.onStep((st) => {
    accel.showLabels(ctx.print || st >= 1);
    update();
  });
  accel.showLabels(ctx.print || ctx.step >= 1);
  peaks.set(`v = ${fmt(peakVelocity(sineEase))} (π/2), |a| = ${fmt(peakAcceleration(sineEase))} (π²/2)`);

  const timePlots = [sPlot, vPlot, aPlot];
  const draw = (t: number): void => {
    runner.draw(t);
    for (const p of timePlots) p.cursor(t);
    const alpha = sineAngle(t);
    sinPlot.cursor(alpha);
    mapping.set(
      `t = ${fmt(t)} → α = ${fmt(alpha)}, sin α = ${fmt(Math.sin(alpha))} → s = ${fmt(sineEase.distance(t), 3)}`,
    );
  };
  const update = (): void => {
    const n = ctx.params.frames;
    const shown = revealed();
    vPlot.data('v', c, shown ? vT : [], vV, 4);
    vPlot.panel.setCaption(shown ? txt.vOverSketch : txt.vCaption);
    SKETCH_T.forEach((t, i) => vPlot.worldInto(t, sketchV(i), sketchBuf, 3 * i));
    sketchLine.setPoints(sketchBuf, SKETCH_T.length);
    vPlot.panel.describe(
      txt.describeSketch(
        SKETCH_T.map((t, i) => [fmt(sketchV(i)), t] as const),
        shown,
      ),
    );
    vPlot.panel.invalidate();
    runner.setProfile(0, sineEase, n);
    runner.panel.describe(txt.describe(n));
    sinPlot.panel.describe(txt.describeSin);
    draw(clock.t);
  };
  runner.scrub(clock);
  for (const p of timePlots) scrubPlot(p, clock);
  scrubPlot(sinPlot, clock, { x: sineAngle, label: txt.scrubSin });
  clock.onTick(draw);
  copyAs(side, () => easingItems(sineEase));
  ctx.onParams(update);
  update();
}
