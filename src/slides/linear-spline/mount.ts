import { lerp, linearSpline } from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import { Formula, num } from '../../scene/formula/formula';
import { Plot, UNIT_SQUARE } from '../../scene/plot/plot';
import { Polyline } from '../../scene/marks/polyline';
import { color } from '../../scene/theme';
import { clockBar } from '../kit/clock-bar';
import { split } from '../kit/layout';
import { pointHandles } from '../kit/point-handles';
import { equalUTicks } from '../kit/equal-u';
import { copyAs, curveItems } from '../kit/copy-as';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import '../hermite/style.css';
import '../hermite-blending/style.css';
import txt from './demo-text';

const B = { x: [-2.4, 2.4] as const, y: [-1.4, 1.4] as const };

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root, 'wide');
  const panel = ctx.stage.panel(main, {
    bounds: B,
    caption: txt.caption,
  });
  const whole = new CurveLine(3 * 4, { width: 4, color: color('linear'), opacity: 0.45 });
  const seg = new Polyline({ capacity: 2, width: 7, color: color('linear') });
  const dot = new Dots({ capacity: 1, size: 20, color: color('object') });
  panel.add(whole, seg, dot);

  const clock = ctx.stage.clock({ duration: 3, loop: true, autoplay: false, start: ctx.params.u });
  clockBar(main, clock, 'u');

  new Formula(side, 'P(u) = (1 - u)\\,p_1 + u\\,p_2');
  const live = new Formula(side, '', true, 'hermite-eqs');
  const plot = new Plot(ctx.stage, side, {
    ...UNIT_SQUARE,
    xLabel: 'u',
    yLabel: txt.weight,
    yTicks: [0, 0.5, 1],
    caption: txt.plotCaption,
    className: 'hb-plot',
  });
  plot.fn(txt.w1, color('lagrange'), (u) => 1 - u, 2, 4);
  plot.fn(txt.w2, color('hermite'), (u) => u, 2, 4);
  const ticks = equalUTicks(panel, ctx, 'ticks', { parent: side, maxSegments: 3 });

  // The first segment is the lecture's "each segment": p1 = pts[0], p2 = pts[1].
  const describe = (): void => {
    const { u, pts } = ctx.params;
    const P = lerp(pts[0]!, pts[1]!, u);
    panel.describe(txt.describe(pts.length, u, P[0]!, P[1]!));
  };
  // Playing sweeps u through the state: the points' part is redone only when the points change
  // (a list the change did not touch keeps its identity), and the panel is described at rest.
  let drawnPts: typeof ctx.params.pts | null = null;
  const dotXyz = new Float64Array(3);
  const update = (): void => {
    const { u, pts } = ctx.params;
    if (pts !== drawnPts) {
      drawnPts = pts;
      whole.setCurve(linearSpline(pts));
      ticks.set(linearSpline(pts));
      seg.setPoints2([pts[0]!, pts[1]!]);
    }
    if (!clock.playing && Math.abs(clock.t - u) > 1e-6) clock.seek(u);
    const P = lerp(pts[0]!, pts[1]!, u);
    dotXyz[0] = P[0]!;
    dotXyz[1] = P[1]!;
    dot.setPoints(dotXyz, 1);
    plot.cursor(u, `u = ${u.toFixed(2)}`);
    live.set(`P(${num(u)}) = ${num(1 - u)}\\,p_1 + ${num(u)}\\,p_2 = (${num(P[0]!)},\\ ${num(P[1]!)})`);
    if (!clock.playing) describe();
    panel.invalidate();
  };
  clock.onState(() => {
    if (!clock.playing) describe();
  });
  pointHandles(panel, ctx, 'pts', {
    min: [B.x[0], B.y[0]],
    max: [B.x[1], B.y[1]],
    color: color('key'),
  });
  // Playing sweeps u (transient, not an undo step); a pause commits where it stopped.
  clock.onTick((t) => {
    const u = Math.round(t * 100) / 100;
    if (Math.abs(u - ctx.params.u) > 1e-6) ctx.set({ u }, { commit: !clock.playing });
  });
  copyAs(side, () => curveItems(linearSpline(ctx.params.pts)));
  ctx.onParams(update);
  update();
}
