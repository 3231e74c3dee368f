import {
  bendingEnergy,
  catmullRomSpline,
  hermiteSpline,
  lagrangeCurve,
  naturalSpline,
  type Curve,
} from '../../math';
import { Arrow } from '../../scene/marks/arrow';
import { CurveLine } from '../../scene/marks/curve-line';
import { Formula } from '../../scene/formula/formula';
import { Handle } from '../../scene/marks/handle';
import { color, type Scheme } from '../../scene/theme';
import { slider } from '../kit/controls';
import { bullets, el, para, split } from '../kit/layout';
import { equalUTicks } from '../kit/equal-u';
import { tangentOf, tipOf } from '../kit/tangent-rig';
import { pointHandles } from '../kit/point-handles';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import '../../scene/plot/plot.css'; // its energy list is a plot legend
import './style.css';
import txt from './demo-text';
import kitText from '../kit/text';

const B = { x: [-2.5, 2.5] as const, y: [-1.6, 1.6] as const };
/** The knot whose tangent the student edits (the middle one). */
const EDIT = 2;

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const panel = ctx.stage.panel(main, {
    bounds: B,
    caption: txt.caption(kitText.tangentNote),
  });
  const kinds: { key: string; name: string; scheme: Scheme; width: number }[] = [
    { key: 'lagrange', name: txt.names.lagrange, scheme: 'lagrange', width: 4 },
    { key: 'catmullRom', name: txt.names.catmullRom, scheme: 'catmullRom', width: 4 },
    { key: 'natural', name: txt.names.natural, scheme: 'natural', width: 7 },
    { key: 'hermite', name: txt.names.hermite, scheme: 'hermite', width: 4 },
  ];
  const lines = kinds.map((k) => new CurveLine(300, { width: k.width, color: color(k.scheme) }));
  const arrow = new Arrow({ width: 4, color: color('hermite') });
  panel.add(...lines, arrow);

  bullets(side, [...txt.bullets]);
  new Formula(side, "E \\approx \\int_0^1 \\lVert P''(u) \\rVert^2 \\, du");
  para(side, txt.energy);
  const list = el('ul', 'legend energy-list', side);
  const rows = kinds.map((k) => {
    const li = el('li', '', list);
    const sw = el('span', 'swatch', li);
    sw.style.background = color(k.scheme);
    el('span', '', li, k.name);
    const out = el('output', 'readout energy-value', li);
    const bar = el('span', 'energy-bar', el('span', 'energy-track', li));
    bar.style.background = color(k.scheme);
    return { out, bar };
  });
  slider(side, ctx, 'tension', { label: txt.tension });
  const verdict = para(side, '', 'energy-verdict');
  // one toggle, ticks on all four curves in their colours
  const ticks = kinds.map((k, i) =>
    equalUTicks(panel, ctx, 'ticks', {
      parent: i === 0 ? side : undefined,
      maxSegments: 4,
      color: color(k.scheme),
    }),
  );

  let naturalTangents: number[][] = [];
  const update = (): void => {
    const { pts, tension, dt } = ctx.params;
    const nat = naturalSpline(pts);
    naturalTangents = nat.tangents.map((t) => [...t]);
    const tangents = naturalTangents.map((t, i) => (i === EDIT ? t.map((v, d) => v + dt[0]![d]!) : t));
    const curves: Curve[] = [
      lagrangeCurve(pts),
      catmullRomSpline(pts, { tension }),
      nat,
      hermiteSpline(pts, tangents),
    ];
    curves.forEach((c, i) => {
      lines[i]!.setCurve(c);
      ticks[i]!.set(c);
    });
    const E = curves.map((c) => bendingEnergy(c));
    const max = Math.max(...E, 1e-9);
    E.forEach((e, i) => {
      rows[i]!.out.textContent = e.toFixed(1);
      rows[i]!.bar.style.width = `${Math.max(1, (100 * e) / max).toFixed(1)}%`;
    });
    const tip = tipOf(pts[EDIT]!, tangents[EDIT]!);
    arrow.set(pts[EDIT]!, tip, 14 / Math.max(1, panel.pixelsPerUnit()));
    tipHandle.refresh();
    const extra = E[3]! - E[2]!;
    verdict.textContent = extra > 0.05 ? txt.costsMore(extra) : txt.equals;
    panel.describe(txt.describe(E[0]!, tension, E[1]!, E[2]!, E[3]!));
    panel.invalidate();
  };

  pointHandles(panel, ctx, 'pts', {
    min: [B.x[0], B.y[0]],
    max: [B.x[1], B.y[1]],
    color: color('key'),
  });
  // The tip stores only the change from the natural tangent, so moving points keeps the edit meaningful.
  const tipHandle = new Handle(panel, {
    label: txt.tangentAtP3,
    // the natural tangent plus the stored change, as update draws it
    get: () => {
      const { pts, dt } = ctx.params;
      const base = naturalSpline(pts).tangents[EDIT]!;
      return tipOf(
        pts[EDIT]!,
        base.map((v, d) => v + dt[0]![d]!),
      );
    },
    min: [B.x[0], B.y[0]],
    max: [B.x[1], B.y[1]],
    color: color('hermite'),
    onMove: (q, phase) => {
      const t = tangentOf(ctx.params.pts[EDIT]!, q);
      const base = naturalTangents[EDIT] ?? [0, 0];
      ctx.set({ dt: [[t[0]! - base[0]!, t[1]! - base[1]!]] }, { commit: phase === 'end' });
    },
  });
  ctx.onParams(update);
  panel.onLayout(update);
  update();
}
