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
import txt from './demo-text';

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
    caption: txt.caption,
  });
  const clock = ctx.stage.clock({ duration: 4, loop: true, autoplay: true, start: 0.4 });
  clockBar(main, clock);
  para(side, txt.problem);
  choices(side, ctx, 'stage', txt.solution, txt.stages);
  slider(side, ctx, 'frames', { label: txt.frames });
  const gaps = readout(side, txt.gaps);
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
    gaps.set(txt.gapsValue(lo, hi));
    const say: Record<Stage, string> = txt.say;
    note.firstElementChild!.textContent = say[stage];
    panel.describe(txt.describe(frames + 1, say[stage], lo, hi, f.length));
    drawNow();
  };
  clock.onTick(drawNow);
  ctx.onParams(rebuild);
  rebuild();
}
