import { bendingEnergy, bezierSpline, catmullRomSpline, continuityAt, lagrangeCurve, linearSpline, missDistance, movedBetween, naturalSpline, type Curve } from '../math';
import { CurveLine } from '../scene/curve-line';
import { Polyline } from '../scene/polyline';
import { color, surface, type Scheme } from '../scene/theme';
import { choices } from './kit/controls';
import { bullets, el, split } from './kit/layout';
import { beforeChange } from './kit/before-change';
import { pointHandles } from './kit/point-handles';
import { ASPECTS } from './choosing-a-curve';
import type slide from './choosing-a-curve';
import type { SlideContext, SlideInstance } from './types';
import '../scene/plot.css'; // its legend is a plot legend

type Pts = readonly (readonly number[])[];
const LABELS = {
  interpolation: 'Interpolation vs. approximation',
  complexity: 'Complexity',
  continuity: 'Continuity',
  local: 'Global vs. local control',
};
/** The lowest continuity order over the curve's joints, from continuityAt. */
function lowestOrder(curve: Curve): number {
  let k = 2;
  for (let i = 1; i < curve.segments; i++) k = Math.min(k, continuityAt(curve, i / curve.segments, 1e-6).k);
  return k;
}
interface Shown {
  name: string;
  scheme: Scheme;
  curve: (p: Pts) => Curve;
}
const SHOWN: Record<(typeof ASPECTS)[number], Shown[]> = {
  interpolation: [
    { name: 'Catmull-Rom: through the points (match data)', scheme: 'catmullRom', curve: (p) => catmullRomSpline(p) },
    { name: 'Bézier: pulled towards them (design)', scheme: 'bezier', curve: (p) => bezierSpline(p) },
  ],
  complexity: [
    { name: 'Lagrange, degree 6', scheme: 'lagrange', curve: (p) => lagrangeCurve(p) },
    { name: 'Catmull-Rom, cubic segments', scheme: 'catmullRom', curve: (p) => catmullRomSpline(p) },
  ],
  continuity: [
    { name: 'Linear segments', scheme: 'linear', curve: (p) => linearSpline(p) },
    { name: 'Catmull-Rom', scheme: 'catmullRom', curve: (p) => catmullRomSpline(p) },
    { name: 'Natural cubic spline', scheme: 'natural', curve: (p) => naturalSpline(p) },
  ],
  local: [
    { name: 'Lagrange (faint: before the drag)', scheme: 'lagrange', curve: (p) => lagrangeCurve(p) },
    { name: 'Catmull-Rom (faint: before the drag)', scheme: 'catmullRom', curve: (p) => catmullRomSpline(p) },
  ],
};

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  main.style.paddingBottom = '56px';
  bullets(side, [
    'Interpolation vs. approximation: match data vs. design',
    'Complexity: efficiency vs. flexibility; cubic is sufficient in general',
    'Continuity',
    'Global vs. local control',
  ]);
  choices(side, ctx, 'aspect', 'Compare', LABELS);
  const legend = el('ul', 'legend choosing-legend', side);
  legend.style.fontSize = '26px'; // the facts are the point of the slide: body size, not legend size
  const panel = ctx.stage.panel(main, { bounds: { x: [-2.3, 2.3], y: [-1.3, 1.4] }, caption: 'compare' });
  const s = surface();
  const polygon = new Polyline({ capacity: 7, width: 2, color: s.axis, opacity: 0.6 });
  const ghosts = [0, 1].map(() => new CurveLine(300, { width: 3, color: s.faint, opacity: 0.9 }));
  const lines = [0, 1, 2].map(() => new CurveLine(300, { width: 5 }));
  panel.add(polygon, ...ghosts, ...lines);

  const last = beforeChange(ctx, 'pts');
  pointHandles(panel, ctx, 'pts', { min: [-2.2, -1.2], max: [2.2, 1.3], color: color('key'), onPhase: last.phase });

  let legendSays = '';
  const update = (): void => {
    const p = ctx.params;
    const before = last.before;
    const list = SHOWN[p.aspect];
    const curves = list.map((c) => c.curve(p.pts));
    const facts: string[] = [];
    lines.forEach((line, i) => {
      const c = list[i];
      if (!c) return line.setCurve(null);
      line.setColor(color(c.scheme));
      line.setCurve(curves[i]!);
      let fact: string;
      if (p.aspect === 'interpolation') {
        const miss = missDistance(curves[i]!, p.pts);
        fact = miss < 1e-3 ? 'passes through all 7' : `misses a point by up to ${miss.toFixed(2)}`;
      } else if (p.aspect === 'complexity') {
        fact = `bending energy ${bendingEnergy(curves[i]!).toFixed(0)}`;
      } else if (p.aspect === 'continuity') {
        fact = `joints C${lowestOrder(curves[i]!)}`;
      } else {
        const m = movedBetween(c.curve(before), curves[i]!, 600, 0.02);
        fact = m.max <= 0.02 ? 'drag a point' : `${Math.round(100 * m.fraction)}% of it moved`;
      }
      facts.push(`${c.name}: ${fact}`);
    });
    // The legend is rebuilt only when what it says changes (not on every move of a drag).
    const said = facts.join('\n');
    if (said !== legendSays) {
      legendSays = said;
      legend.replaceChildren();
      facts.forEach((f, i) => {
        const li = el('li', '', legend);
        el('span', 'swatch', li).style.background = color(list[i]!.scheme);
        el('span', '', li, f);
      });
    }
    ghosts.forEach((g, i) => g.setCurve(p.aspect === 'local' ? list[i]!.curve(before) : null));
    polygon.setPoints2(p.aspect === 'interpolation' ? p.pts : []);
    panel.setCaption(LABELS[p.aspect]);
    panel.describe(`${LABELS[p.aspect]} on the same 7 points. ${facts.join('. ')}.`);
    panel.invalidate();
  };
  ctx.onParams(update);
  update();
}
