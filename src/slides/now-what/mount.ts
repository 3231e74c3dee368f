import { arcLengthAt, constantSpeed, moveAlong, sineEase, type Curve, type Motion } from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import type { Panel } from '../../scene/panel/panel';
import { color, surface, type Scheme } from '../../scene/theme';
import { ARC_BOUNDS, arcCurve, keyHandles } from '../kit/arc-keys';
import { clockBar } from '../kit/clock-bar';
import { scrubPath } from '../kit/scrub';
import { describeWhenStill } from '../kit/describe-still';
import { slider } from '../kit/controls';
import { bullets, el, row } from '../kit/layout';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import txt from './demo-text';

/** The three timings compared: the same path, three ways of turning time t into a place on it. */
const TIMINGS: readonly { scheme: Scheme; name: keyof typeof txt.names; rule: string }[] = [
  { scheme: 'uniformU', name: 'uniformU', rule: 'u = t' },
  { scheme: 'uniformS', name: 'uniformS', rule: 's = L·t' },
  // 'accent', not 'sine': the palette gives sine and uniformS the same blue in the dark theme
  { scheme: 'accent', name: 'ease', rule: 's = L·ease(t)' },
];

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const col = el('div', 'arc-col', ctx.root);
  const top = el('div', 'arc-top', col);
  bullets(top, [...txt.bullets]);
  const panelRow = row(col);
  const clock = ctx.stage.clock({ duration: 5, loop: true, autoplay: true, start: 0.4 });
  clockBar(col, clock);
  slider(top, ctx, 'marks', { label: txt.marks });

  const views = TIMINGS.map((tm) => {
    const panel: Panel = ctx.stage.panel(panelRow, { bounds: ARC_BOUNDS, caption: txt.names[tm.name] });
    const tag = el('span', 'arc-tag', panel.overlay);
    tag.style.color = color(tm.scheme);
    const path = new CurveLine(300, { width: 4, color: surface().faint });
    const marks = new Dots({ capacity: 32, size: 13, color: color(tm.scheme), opacity: 0.75 });
    const keys = new Dots({ capacity: 5, size: 10, color: color('key') });
    const mover = new Dots({ capacity: 1, size: 28, color: color(tm.scheme) });
    panel.add(path, marks, keys, mover);
    return { ...tm, panel, tag, path, marks, keys, mover, percent: -1 };
  });

  let curve: Curve = arcCurve(ctx.params.keys);
  let motions: Motion[] = [];
  /** Place on the path at time t for timing i: writes x, y into `out` at `offset`, returns the fraction of the length covered. */
  const placeAt = (i: number, t: number, out: Float64Array, offset = 0): number => {
    const m = motions[i - 1];
    const u = m ? m.uAt(t) : t;
    curve.atInto(u, out, offset);
    const L = motions[0]!.length;
    const s = m ? m.sAt(t) : arcLengthAt(motions[0]!.table, u);
    return L > 0 ? s / L : 0;
  };
  const point = new Float64Array(3); // x, y, 0: a mover, rewritten in place every tick

  const drawFrame = (t: number): void => {
    for (let i = 0; i < views.length; i++) {
      const v = views[i]!;
      const percent = Math.round(100 * placeAt(i, t, point));
      v.mover.setPoints(point, 1);
      if (percent !== v.percent) {
        v.percent = percent;
        v.tag.textContent = txt.tag(v.rule, percent);
      }
      v.panel.invalidate();
    }
  };
  const describe = describeWhenStill(clock, views[0]!.panel, (t) => {
    const said = views.map((v, i) =>
      txt.covered(txt.lower[v.name], Math.round(100 * placeAt(i, t, new Float64Array(3)))),
    );
    return txt.describe(t.toFixed(2), said);
  });

  const rebuild = (): void => {
    const p = ctx.params;
    curve = arcCurve(p.keys);
    motions = [moveAlong(curve, constantSpeed), moveAlong(curve, sineEase)];
    views.forEach((v, i) => {
      v.path.setCurve(curve);
      v.keys.setPoints2(p.keys);
      const flat = new Float64Array(3 * (p.marks + 1));
      for (let k = 0; k <= p.marks; k++) placeAt(i, k / p.marks, flat, 3 * k);
      v.marks.setPoints(flat, p.marks + 1);
    });
    drawFrame(clock.t);
    for (const o of objects) o.place();
    describe();
  };

  // Each view's object scrubs the one clock; placeAt writes its position (before rebuild: the curve's start).
  const objects = views.map((v, i) =>
    scrubPath(v.panel, clock, {
      at: (t, out) => void (motions.length ? placeAt(i, t, out) : curve.atInto(0, out)),
      label: txt.scrub(txt.lower[v.name]),
    }),
  );
  keyHandles(
    views.map((v) => v.panel),
    ctx,
    'keys',
  );
  clock.onTick(drawFrame);
  ctx.onParams(rebuild);
  rebuild();
}
