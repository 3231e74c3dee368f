import { constantSpeed, invertMonotone, moveAlong, sineEase, type Curve, type Motion } from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import { Formula, num } from '../../scene/formula/formula';
import { Plot, UNIT_SQUARE } from '../../scene/plot/plot';
import { color, surface } from '../../scene/theme';
import { ARC_BOUNDS, arcCurve, keyHandles } from '../kit/arc-keys';
import { clockBar } from '../kit/clock-bar';
import { PanelGuide, type GuideStop } from '../kit/panel-guide';
import { scrubPath, scrubPlot } from '../kit/scrub';
import { describeWhenStill } from '../kit/describe-still';
import { choices, slider } from '../kit/controls';
import { el, row } from '../kit/layout';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import './style.css';
import txt from './demo-text';

const PROFILES = { constant: constantSpeed, ease: sineEase } as const;

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const col = el('div', 'arc-col', ctx.root);
  const top = el('div', 'arc-top', col);
  const chain = new Formula(top, '', true, 'arc-chain');
  chain.el.style.flex = '1';
  choices(top, ctx, 'profile', txt.speedCurve, txt.profiles);
  slider(top, ctx, 'n', { label: txt.intervals }).parentElement!.style.width = '360px';

  const panels = row(col);
  const speedPlot = new Plot(ctx.stage, panels, {
    ...UNIT_SQUARE,
    xLabel: 't',
    yLabel: 's / L',
    caption: txt.speedCaption,
    legend: false,
  });
  const tablePlot = new Plot(ctx.stage, panels, {
    ...UNIT_SQUARE,
    xLabel: 's / L',
    yLabel: 'u',
    caption: txt.tableCaption,
    legend: false,
  });
  const path = ctx.stage.panel(panels, { bounds: ARC_BOUNDS, caption: txt.pathCaption });
  path.el.style.flex = '1.4';
  const clock = ctx.stage.clock({ duration: 4, loop: true, autoplay: true, start: 0.3 });
  clockBar(col, clock, 't*');

  const faint = new CurveLine(300, { width: 4, color: surface().faint });
  const done = new CurveLine(300, { width: 7, color: color('accent') });
  const mover = new Dots({ capacity: 1, size: 28, color: color('accent') });
  path.add(faint, done, mover);
  const rows = new Dots({ capacity: 201, size: 9, color: color('linear') });
  tablePlot.panel.add(rows);

  let curve: Curve = arcCurve(ctx.params.keys);
  let motion: Motion = moveAlong(curve, PROFILES[ctx.params.profile], { samples: ctx.params.n });
  speedPlot.fn('s/L', color('accent'), (t) => PROFILES[ctx.params.profile].distance(t));

  // The point P(u*), written in place every tick (x, y, z for the mover's dot).
  const point = new Float64Array(3);
  // One guide carries t* up to s(t*), across to s* on the table's axis, up to u*, and over to P.
  const guide = new PanelGuide(panels, [speedPlot.panel, tablePlot.panel, path], color('accent'), 5);
  const stops: GuideStop[] = [
    { panel: speedPlot.panel, x: 0, y: 0, label: 't*' },
    { panel: speedPlot.panel, x: 0, y: 0, label: '' },
    { panel: tablePlot.panel, x: 0, y: 0, label: 's*' },
    { panel: tablePlot.panel, x: 0, y: 0, label: 'u*' },
    { panel: path, x: 0, y: 0, label: 'P' },
  ];
  const describe = describeWhenStill(clock, path, (t) => {
    const st = motion.stages(t);
    return txt.describe(
      t.toFixed(2),
      num(st.s),
      num(motion.length),
      num(st.u, 3),
      num(st.point[0]!),
      num(st.point[1]!),
    );
  });
  const drawFrame = (t: number): void => {
    const u = motion.uAt(t);
    const s = motion.sAt(t);
    const L = motion.length;
    const f = L > 0 ? s / L : 0;
    speedPlot.cursor(t, `t* = ${t.toFixed(2)}`);
    tablePlot.cursor(f, `s*/L = ${num(f)}`);
    curve.atInto(u, point);
    mover.setPoints(point, 1);
    done.setCurveRange(curve, 0, u);
    const [a, b, c, d, e] = stops as [GuideStop, GuideStop, GuideStop, GuideStop, GuideStop];
    a.x = b.x = t;
    b.y = c.x = d.x = f;
    d.y = u;
    e.x = point[0]!;
    e.y = point[1]!;
    guide.set(stops);
    // a narrow column breaks the chain only after an arrow: each name stays with its value
    chain.set(
      `P(u^*) = \\nobreak (${num(point[0]!)}, ${num(point[1]!)}) \\;\\leftarrow\\; u^* = \\nobreak ${num(u, 3)} \\;\\leftarrow\\; s^* = \\nobreak ${num(s)} \\;\\leftarrow\\; t^* = \\nobreak ${t.toFixed(2)}`,
    );
    path.invalidate();
  };

  const rebuild = (): void => {
    const p = ctx.params;
    curve = arcCurve(p.keys);
    motion = moveAlong(curve, PROFILES[p.profile], { samples: p.n });
    faint.setCurve(curve);
    speedPlot.setFn('s/L', (t) => PROFILES[p.profile].distance(t));
    const { u, s, length: L } = motion.table;
    const xs = Array.from(s, (v) => (L > 0 ? v / L : 0));
    tablePlot.data('u(s)', color('linear'), xs, u);
    const flat: number[] = [];
    xs.forEach((x, i) => flat.push(...tablePlot.world(x, u[i]!), 0));
    rows.setPoints(flat, xs.length);
    drawFrame(clock.t);
    object.place();
    describe();
  };

  // Scrub t* from any stage: the speed plot's cursor, the table's (s*/L back to t* through s(t)), the point.
  const object = scrubPath(path, clock, {
    at: (t, out) => void motion.atInto(t, out),
    label: txt.scrubPoint,
    symbol: 't*',
  });
  scrubPlot(speedPlot, clock, { label: txt.scrubSpeed, symbol: 't*' });
  scrubPlot(tablePlot, clock, {
    x: (t) => PROFILES[ctx.params.profile].distance(t),
    t: (f) => invertMonotone((t) => PROFILES[ctx.params.profile].distance(t), f),
    label: txt.scrubTable,
    symbol: 't*',
  });
  keyHandles([path], ctx, 'keys');
  clock.onTick(drawFrame);
  ctx.onParams(rebuild);
  rebuild();
}
