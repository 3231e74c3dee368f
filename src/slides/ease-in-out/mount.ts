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

/** Arc length (fraction of the path) covered in each frame of n equal time steps. */
function frameSteps(distance: (t: number) => number, n: number): number[] {
  return Array.from({ length: n }, (_, k) => distance((k + 1) / n) - distance(k / n));
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const ease = color('sine');
  const runner = new PathRunner(ctx.stage, main, {
    caption: 'Spacing chart: marks at equal time steps bunch at both ends',
    runners: [{ color: ease }],
  });
  const clock = ctx.stage.clock({ duration: 3, loop: true, autoplay: true, start: 0.2 });
  clockBar(main, clock);
  const plots = row(main);
  const sPlot = quantityPlot(ctx.stage, plots, 's', {
    x: [-0.04, 1.04],
    y: [-0.04, 1.04],
    caption: 'Equal samples of t → arc length s for each frame',
  });
  sPlot.fn('ease-in/ease-out s(t)', ease, (t) => sineEase.distance(t), 240);
  // Each sample: up from the t axis to the curve, across to the s axis, and back the same way
  // (one line for all samples: retracing avoids diagonal joins).
  const guides = new Polyline({ capacity: (MAX_FRAMES + 1) * 5 + 1, width: 2, color: ease, opacity: 0.55 });
  const axisMarks = new Dots({ capacity: MAX_FRAMES + 1, size: 14, color: ease });
  sPlot.panel.add(guides, axisMarks);

  bullets(side, [
    'Assume that the motion starts and stops at the beginning and end of the motion curve',
    'Equally spaced samples in time specify arc length required for that frame',
  ]);
  slider(side, ctx, 'frames', { label: 'Frames (equal time steps)' });
  const first = readout(side, 'First frame');
  const middle = readout(side, 'Middle frame');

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
    first.set(`Δs = ${fmt(steps[0]!, 3)} of the path`);
    middle.set(`Δs = ${fmt(mid, 3)}, ${fmt(mid / Math.max(steps[0]!, 1e-12), 0)}× the first`);
    runner.panel.describe(
      `Ease-in/ease-out with ${n} frames at equal time steps: the first and last frames move only ${fmt(steps[0]!, 3)} of the path, ` +
        `the middle frame ${fmt(mid, 3)}. The marks on the path and on the s axis bunch at both ends.`,
    );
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
