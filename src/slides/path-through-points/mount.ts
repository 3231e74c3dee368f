import { arcLengthAt, catmullRomSpline, constantSpeed, moveAlong, sineEase, type Curve } from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import { CHARACTER, Silhouettes } from '../../scene/marks/silhouette';
import { color } from '../../scene/theme';
import { clockBar } from '../kit/clock-bar';
import { choices, slider } from '../kit/controls';
import { bullets, para, readout, split } from '../kit/layout';
import { pointHandles } from '../kit/point-handles';
import { MAX_DOTS } from './slide';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';

type Stage = 'curve' | 'even' | 'speed';
/** The curve parameter of each of n + 1 frames at t = i/n, for each stage of the solution. */
function frameParams(
  curve: Curve,
  stage: Stage,
  n: number,
): { us: number[]; at: (t: number) => number; length: number } {
  if (stage === 'curve') {
    const m = moveAlong(curve, constantSpeed, { samples: 200 }); // only for its table's length
    return { us: Array.from({ length: n + 1 }, (_, i) => i / n), at: (t) => t, length: m.length };
  }
  const m = moveAlong(curve, stage === 'even' ? constantSpeed : sineEase, { samples: 200 });
  return { us: Array.from({ length: n + 1 }, (_, i) => m.uAt(i / n)), at: (t) => m.uAt(t), length: m.length };
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const panel = ctx.stage.panel(main, {
    bounds: { x: [-2, 2], y: [-1.1, 1.1] },
    caption: 'Path through the points; dots are frames',
  });
  const clock = ctx.stage.clock({ duration: 4, loop: true, autoplay: true, start: 0.4 });
  clockBar(main, clock);
  para(side, 'Problem: generate a path through points at designated times with smooth motion.');
  choices(side, ctx, 'stage', 'Solution', {
    curve: '1. Generate a space curve',
    even: '2. Distribute points evenly along curve',
    speed: '3. Speed control: vary points temporally',
  });
  slider(side, ctx, 'frames', { label: 'Frames' });
  const gaps = readout(side, 'Gaps along the curve');
  const note = bullets(side, ['']);

  const line = new CurveLine(300, { width: 4, color: color('catmullRom') });
  const dots = new Dots({ capacity: MAX_DOTS, size: 14, color: color('uniformU') });
  const mover = new Silhouettes(CHARACTER, 1, color('object'));
  panel.add(line, dots, mover);

  let curve: Curve = catmullRomSpline(ctx.params.keys);
  let at = (t: number): number => t;
  const drawNow = (): void => {
    const u = at(clock.t);
    mover.setOnCurve(curve, u, 0.22);
    panel.invalidate();
  };
  pointHandles(panel, ctx, 'keys', {
    min: [-1.9, -1],
    max: [1.9, 1],
    color: color('key'),
  });
  const rebuild = (): void => {
    const { keys, stage, frames } = ctx.params;
    curve = catmullRomSpline(keys);
    line.setCurve(curve);
    const f = frameParams(curve, stage, frames);
    at = f.at;
    const scheme = stage === 'curve' ? 'uniformU' : stage === 'even' ? 'uniformS' : 'sine';
    dots.setColor(color(scheme));
    dots.setPoints2(f.us.map((u) => curve.at(u)));
    const table = moveAlong(curve, constantSpeed, { samples: 200 }).table;
    const s = f.us.map((u) => arcLengthAt(table, u));
    const g = s.slice(1).map((v, i) => v - s[i]!);
    const lo = Math.min(...g);
    const hi = Math.max(...g);
    gaps.set(`shortest ${lo.toFixed(3)}, longest ${hi.toFixed(3)}`);
    const say: Record<Stage, string> = {
      curve: 'Equal steps in u: frames bunch up on short segments and spread out on long ones.',
      even: 'Equal steps in arc length: the frames are evenly spaced, constant speed.',
      speed: 'Ease-in/ease-out in time: frames crowd at the start and end, spread out in the middle.',
    };
    note.firstElementChild!.textContent = say[stage];
    panel.describe(
      `A smooth curve through 5 points with ${frames + 1} frames marked. ${say[stage]} Gaps range from ${lo.toFixed(3)} to ${hi.toFixed(3)} along a path of length ${f.length.toFixed(2)}.`,
    );
    drawNow();
  };
  clock.onTick(drawNow);
  ctx.onParams(rebuild);
  rebuild();
}
