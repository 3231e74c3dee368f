import { sineEase } from '../../math';
import { Dots } from '../../scene/marks/dots';
import { Polyline } from '../../scene/marks/polyline';
import { color } from '../../scene/theme';
import { clockBar } from '../kit/clock-bar';
import { slider } from '../kit/controls';
import { scrubPlot } from '../kit/scrub';
import { fmt, PathRunner, quantityPlot } from '../kit/ease-views';
import { bullets, readout, row, split } from '../kit/layout';
import { copyAs, easingItems } from '../kit/copy-as';
import { MAX_FRAMES } from './slide';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import txt from './demo-text';

/** Arc length (fraction of the path) covered in each frame of n equal time steps. */
function frameSteps(distance: (t: number) => number, n: number): number[] {
  return Array.from({ length: n }, (_, k) => distance((k + 1) / n) - distance(k / n));
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const ease = color('sine');
  const runner = new PathRunner(ctx.stage, main, {
    caption: txt.caption,
    runners: [{ color: ease }],
  });
  const clock = ctx.stage.clock({ duration: 3, loop: true, autoplay: true, start: 0.2 });
  clockBar(main, clock);
  const plots = row(main);
  const sPlot = quantityPlot(ctx.stage, plots, 's', {
    x: [-0.04, 1.04],
    y: [-0.04, 1.04],
    caption: txt.plotCaption,
  });
  sPlot.fn(txt.series, ease, (t) => sineEase.distance(t), 240);
  // Each sample: up from the t axis to the curve, across to the s axis, and back the same way
  // (one line for all samples: retracing avoids diagonal joins).
  const guides = new Polyline({ capacity: (MAX_FRAMES + 1) * 5 + 1, width: 2, color: ease, opacity: 0.55 });
  const axisMarks = new Dots({ capacity: MAX_FRAMES + 1, size: 14, color: ease });
  sPlot.panel.add(guides, axisMarks);

  bullets(side, [...txt.bullets]);
  slider(side, ctx, 'frames', { label: txt.frames });
  const first = readout(side, txt.first);
  const middle = readout(side, txt.middle);

  const draw = (t: number): void => {
    runner.draw(t);
    sPlot.cursor(t);
  };
  const update = (): void => {
    const n = ctx.params.frames;
    runner.setProfile(0, sineEase, n);
    const pts: number[] = [];
    const marks: number[] = [];
    for (let k = 0; k <= n; k++) {
      const [x, y] = sPlot.world(k / n, sineEase.distance(k / n));
      const [x0, y0] = sPlot.world(0, 0);
      pts.push(x, y0, 0, x, y, 0, x0, y, 0, x, y, 0, x, y0, 0);
      marks.push(x0, y, 0);
    }
    guides.setPoints(pts);
    axisMarks.setPoints(marks);
    const steps = frameSteps((t) => sineEase.distance(t), n);
    const mid = steps[Math.floor((n - 1) / 2)]!;
    first.set(txt.firstValue(fmt(steps[0]!, 3)));
    middle.set(txt.middleValue(fmt(mid, 3), fmt(mid / Math.max(steps[0]!, 1e-12), 0)));
    runner.panel.describe(txt.describe(n, fmt(steps[0]!, 3), fmt(mid, 3)));
    sPlot.panel.invalidate();
    draw(clock.t);
  };
  runner.scrub(clock);
  scrubPlot(sPlot, clock);
  clock.onTick(draw);
  copyAs(side, () => easingItems(sineEase));
  ctx.onParams(update);
  update();
}
