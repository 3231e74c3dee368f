import {
  bezierSpline,
  catmullRomSpline,
  continuityAt,
  hermiteSpline,
  lagrangeCurve,
  linearSpline,
  naturalSpline,
  type Curve,
  type PiecewiseCubic,
  type Point,
  sampleAtU,
} from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { num as fmt } from '../../scene/formula/formula';
import { Polyline } from '../../scene/marks/polyline';
import { color, surface, type Scheme } from '../../scene/theme';
import { toggle } from '../kit/controls';
import { el, para, split } from '../kit/layout';
import { pointHandles } from '../kit/point-handles';
import { copyAs, curveItems } from '../kit/copy-as';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import '../../scene/plot/plot.css'; // the measured list is a plot legend
import './style.css';
import txt from './demo-text';

const BOUNDS = { x: [-2, 2], y: [-1.2, 1.2] } as const;
type Key = 'linear' | 'lagrange' | 'hermite' | 'bezier' | 'catmullRom' | 'natural';
interface Row {
  key: Key;
  name: string;
  slide: string;
  interpolating: string;
  local: string;
  perSegment: string;
  /** The continuity the scheme guarantees at every joint, whatever the points (a property of the scheme). */
  design: string;
  build: (p: readonly Point[]) => Curve;
}
const ROWS: readonly Row[] = [
  {
    key: 'linear',
    design: 'C0',
    name: 'linear',
    slide: 'linear-spline',
    interpolating: 'yes',
    local: 'yes',
    perSegment: '2',
    build: linearSpline,
  },
  {
    key: 'lagrange',
    design: 'C∞',
    name: 'Lagrange',
    slide: 'lagrange',
    interpolating: 'yes',
    local: 'no',
    perSegment: 'all 7',
    build: lagrangeCurve,
  },
  {
    key: 'hermite',
    design: 'C1',
    name: 'Hermite*',
    slide: 'hermite',
    interpolating: 'yes',
    local: 'yes',
    perSegment: '2 + 2 tangents',
    build: (p) => hermiteSpline(p, catmullRomSpline(p).tangents),
  },
  {
    key: 'bezier',
    design: 'C0†',
    name: 'Bézier',
    slide: 'bezier',
    interpolating: 'p1, p4, p7',
    local: 'yes',
    perSegment: '4',
    build: bezierSpline,
  },
  {
    key: 'catmullRom',
    design: 'C1',
    name: 'Catmull-Rom',
    slide: 'catmull-rom',
    interpolating: 'yes',
    local: 'yes',
    perSegment: '4',
    build: (p) => catmullRomSpline(p),
  },
  {
    key: 'natural',
    design: 'C2',
    name: 'natural spline',
    slide: 'splines',
    interpolating: 'yes',
    local: 'no',
    perSegment: 'all 7',
    build: naturalSpline,
  },
];
/** The continuity a composite curve has at all its joints, from continuityAt: "C0", "G1", "C1", "C2". */
export function jointContinuity(curve: Curve): string {
  if (curve.segments < 2) return 'C∞';
  const joints = Array.from({ length: curve.segments - 1 }, (_, i) =>
    continuityAt(curve, (i + 1) / curve.segments),
  );
  const k = Math.min(...joints.map((c) => c.k));
  if (k < 0) return 'none';
  if (k === 0 && joints.every((c) => c.g1)) return 'G1';
  return `C${k}`;
}
/** Lowest and highest y a curve reaches (sampled), for the text alternative; run on every move. */
function yRange(curve: Curve, samples = 200): [number, number] {
  yBuf = sampleAtU(curve, samples + 1, yBuf);
  const d = curve.dimension;
  let lo = Infinity;
  let hi = -Infinity;
  for (let i = 0; i <= samples; i++) {
    const y = yBuf[i * d + 1]!;
    if (y < lo) lo = y;
    if (y > hi) hi = y;
  }
  return [lo, hi];
}
let yBuf: Float64Array = new Float64Array(0);
/** A row's scheme name in the language shown. */
const nameOf = (r: { key: Key }): string => txt.names[r.key];
/** A table cell's words in the language shown (the rows are written in English). */
const cellText = (v: string): string =>
  v === 'yes'
    ? txt.yes
    : v === 'no'
      ? txt.no
      : v === 'all 7'
        ? txt.all7
        : v === '2 + 2 tangents'
          ? txt.twoAndTangents
          : v;
const cellStyle = (c: HTMLElement): void => {
  c.style.padding = '4px 8px';
  c.style.borderBottom = '1px solid var(--rule)';
  c.style.textAlign = 'left';
};

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root, 'wide');
  const panel = ctx.stage.panel(main, {
    bounds: BOUNDS,
    caption: txt.caption,
  });

  const table = el('table', 'summary-table', side);
  table.style.borderCollapse = 'collapse';
  table.style.fontSize = '26px';
  const head = el('tr', '', el('thead', '', table));
  const headers = txt.headers;
  for (const h of headers) {
    const th = el('th', '', head, h);
    cellStyle(th);
    th.style.color = 'var(--muted)';
  }
  const body = el('tbody', '', table);
  for (const r of ROWS) {
    const tr = el('tr', '', body);
    const cells = headers.map((h, i) => {
      const td = el('td', '', tr);
      cellStyle(td);
      // Reflowed, a row is stacked and each value says its column (curves-summary.css).
      if (i > 0) td.dataset.label = h;
      return td;
    });
    const show = toggle(cells[0]!, ctx, r.key, '');
    show.setAttribute('aria-label', txt.show(nameOf(r)));
    show.style.flexShrink = '0';
    const a = el('a', '', show.parentElement!, nameOf(r));
    a.href = ctx.href(r.slide);
    a.style.color = color(r.key as Scheme);
    a.style.fontWeight = '700';
    a.style.whiteSpace = 'nowrap';
    a.setAttribute('aria-label', txt.goTo(nameOf(r)));
    cells[1]!.textContent = cellText(r.interpolating);
    cells[2]!.textContent = cellText(r.local);
    cells[3]!.textContent = r.design;
    cells[4]!.textContent = cellText(r.perSegment);
  }
  para(side, txt.footnote).style.fontSize = '26px';

  // What these seven points give, measured at the joints: data, not a property of the scheme, so
  // apart from the table (Bézier measures C0 here because p3, p4, p5 are not on one line).
  // a div: a <section> inside a slide makes reveal.js treat the slide as a vertical stack (kit/predict.ts)
  const measured = el('div', 'summary-measured', side);
  el('h3', 'summary-measured-title', measured, txt.measured);
  const mlist = el('ul', 'legend summary-measured-list', measured);
  const contCells = new Map<Key, HTMLElement>();
  for (const r of ROWS) {
    const li = el('li', '', mlist);
    el('span', 'swatch', li).style.background = color(r.key as Scheme);
    el('span', '', li, txt.measuredName(nameOf(r).replace('*', '')));
    contCells.set(r.key, el('span', 'summary-measured-value', li));
  }

  const polygon = new Polyline({ capacity: 7, width: 3, color: surface().faint, opacity: 0.8 });
  const lines = new Map<Key, CurveLine>(
    ROWS.map((r) => [
      r.key,
      // Hermite is drawn wide and pale under Catmull-Rom: the two coincide
      new CurveLine(
        240,
        r.key === 'hermite'
          ? { width: 12, color: color('hermite'), opacity: 0.4 }
          : { width: 4, color: color(r.key) },
      ),
    ]),
  );
  panel.add(
    polygon,
    lines.get('hermite')!,
    ...ROWS.filter((r) => r.key !== 'hermite').map((r) => lines.get(r.key)!),
  );

  const update = (): void => {
    const v = ctx.params;
    const words: string[] = [];
    for (const r of ROWS) {
      const curve = r.build(v.p);
      const line = lines.get(r.key)!;
      line.setCurve(curve);
      line.visible = v[r.key];
      const cell = contCells.get(r.key)!;
      const joints = jointContinuity(curve) === 'none' ? txt.none : jointContinuity(curve);
      if (cell.textContent !== joints) cell.textContent = joints; // the DOM only when it changes
      if (v[r.key]) {
        const [lo, hi] = yRange(curve);
        words.push(txt.range(nameOf(r).replace('*', ''), fmt(lo), fmt(hi)));
      }
    }
    polygon.visible = v.bezier;
    polygon.setPoints2(v.p);
    const [lo, hi] = [Math.min(...v.p.map((q) => q[1]!)), Math.max(...v.p.map((q) => q[1]!))];
    panel.describe(txt.describe(fmt(lo), fmt(hi), words));
    panel.invalidate();
  };

  pointHandles(panel, ctx, 'p', {
    min: [BOUNDS.x[0], BOUNDS.y[0]],
    max: [BOUNDS.x[1], BOUNDS.y[1]],
    color: color('key'),
  });
  // every cubic scheme shown, by name (Lagrange is one polynomial of degree 6: no exact cubic Béziers)
  const cubic = (c: Curve): c is PiecewiseCubic => 'hermiteGeometry' in c && c.degree <= 3;
  copyAs(side, () =>
    ROWS.filter((r) => ctx.params[r.key]).flatMap((r) => {
      const c = r.build(ctx.params.p);
      return cubic(c)
        ? curveItems(
            c,
            r.key === 'catmullRom' ? { points: ctx.params.p, tension: 0.5 } : undefined,
            nameOf(r).replace('*', ''),
          )
        : [];
    }),
  );
  ctx.onParams(update);
  update();
}
