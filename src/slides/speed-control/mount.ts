import { constantSpeed, moveAlong, sineEase, type Curve, type Motion } from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import { Formula, num } from '../../scene/formula/formula';
import { Plot, UNIT_SQUARE } from '../../scene/plot/plot';
import { color, surface } from '../../scene/theme';
import { ARC_BOUNDS, arcCurve, keyHandles } from '../kit/arc-keys';
import { clockBar } from '../kit/clock-bar';
import { scrubPath, scrubPlot } from '../kit/scrub';
import { describeWhenStill } from '../kit/describe-still';
import { choices, slider } from '../kit/controls';
import { predict } from '../kit/predict';
import { bullets, readout, row, split } from '../kit/layout';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import './style.css';
import txt from './demo-text';

const PROFILES = { constant: constantSpeed, ease: sineEase } as const;

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  bullets(side, [...txt.bullets]);
  const law = new Formula(side, '');
  choices(side, ctx, 'profile', txt.speedCurve, txt.profiles);
  slider(side, ctx, 'marks', { label: txt.marks });
  const now = readout(side, txt.now);
  predict(side, ctx, {
    question: txt.question,
    guess: {
      key: 'guess',
      legend: txt.prediction,
      labels: txt.guesses,
    },
    verdict: (p) => (p.guess === 'bunched' ? txt.right : p.guess === 'even' ? txt.no : '') + txt.answer,
  });

  const panels = row(main);
  const path = ctx.stage.panel(panels, { bounds: ARC_BOUNDS, caption: txt.pathCaption });
  // Equal widths: the distance–time plot is about as wide as tall, so slope 1 reads as 45°.
  path.el.style.flex = '1';
  const plot = new Plot(ctx.stage, panels, {
    ...UNIT_SQUARE,
    xLabel: 't',
    yLabel: 's / L',
    caption: txt.plotCaption,
  });
  plot.panel.el.style.flex = '1';
  // Square drawing area (at most as tall as it is wide), centred in the column: slope 1 at 45°.
  plot.panel.el.classList.add('speed-control-square');
  const clock = ctx.stage.clock({ duration: 4, loop: true, autoplay: true, start: 0.35 });
  clockBar(main, clock);

  const scheme = (): string => color(ctx.params.profile === 'constant' ? 'uniformS' : 'accent');
  const faint = new CurveLine(300, { width: 4, color: surface().faint });
  const done = new CurveLine(300, { width: 6, color: scheme() });
  const marks = new Dots({ capacity: 32, size: 13, color: scheme(), opacity: 0.8 });
  const mover = new Dots({ capacity: 1, size: 28, color: scheme() });
  path.add(faint, done, marks, mover);
  plot.fn('s(t) / L', scheme(), (t) => PROFILES[ctx.params.profile].distance(t));
  const plotMarks = new Dots({ capacity: 32, size: 13, color: scheme(), opacity: 0.8 });
  plot.panel.add(plotMarks);

  let curve: Curve = arcCurve(ctx.params.keys);
  let motion: Motion = moveAlong(curve, constantSpeed);

  const point = new Float64Array(3); // the mover, rewritten in place every tick
  const drawFrame = (t: number): void => {
    const u = motion.uAt(t);
    const L = motion.length;
    curve.atInto(u, point);
    mover.setPoints(point, 1);
    done.setCurveRange(curve, 0, u);
    plot.cursor(t, `t = ${t.toFixed(2)}`);
    now.set(txt.nowValue(t.toFixed(2), num(motion.sAt(t)), num(L)));
    path.invalidate();
  };
  const describe = describeWhenStill(clock, path, (t) => {
    const s = motion.sAt(t);
    const L = motion.length;
    return txt.describe(
      t.toFixed(2),
      num(s),
      num(L),
      Math.round(L > 0 ? (100 * s) / L : 0),
      ctx.params.profile === 'constant',
    );
  });

  const rebuild = (): void => {
    const p = ctx.params;
    curve = arcCurve(p.keys);
    motion = moveAlong(curve, PROFILES[p.profile]);
    const c = scheme();
    for (const o of [done, marks, mover]) o.setColor(c);
    plotMarks.setColor(c);
    plot.setColor('s(t) / L', c); // the curve and its legend follow the chosen speed curve's colour
    faint.setCurve(curve);
    plot.setFn('s(t) / L', (t) => PROFILES[p.profile].distance(t));
    const flat: number[] = [];
    const pflat: number[] = [];
    for (let k = 0; k <= p.marks; k++) {
      const st = motion.stages(k / p.marks);
      flat.push(st.point[0]!, st.point[1]!, 0);
      pflat.push(...plot.world(k / p.marks, PROFILES[p.profile].distance(k / p.marks)), 0);
    }
    marks.setPoints(flat, p.marks + 1);
    plotMarks.setPoints(pflat, p.marks + 1);
    const L = num(motion.length);
    law.set(
      p.profile === 'constant'
        ? `s(t) = L\\,t = ${L}\\,t`
        : `s(t) = L\\left(\\tfrac{1}{2}\\sin\\!\\left(t\\pi - \\tfrac{\\pi}{2}\\right) + \\tfrac{1}{2}\\right),\\; L = ${L}`,
    );
    drawFrame(clock.t);
    object.place();
    describe();
  };

  const object = scrubPath(path, clock, { at: (t, out) => void motion.atInto(t, out) });
  scrubPlot(plot, clock);
  keyHandles([path], ctx, 'keys');
  clock.onTick(drawFrame);
  ctx.onParams(rebuild);
  rebuild();
}
