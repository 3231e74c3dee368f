import {
  bezierSpline,
  catmullRomSpline,
  continuityAt,
  lagrangeCurve,
  linearSpline,
  missDistance,
  movedBetween,
  naturalSpline,
  type Curve,
} from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Polyline } from '../../scene/marks/polyline';
import { color, surface, type Scheme } from '../../scene/theme';
import { choices } from '../kit/controls';
import { bullets, el, split } from '../kit/layout';
import { beforeChange } from '../kit/before-change';
import { pointHandles } from '../kit/point-handles';
import { predict } from '../kit/predict';
import { ASPECTS } from './slide';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import '../../scene/plot/plot.css'; // its legend is a plot legend

type Pts = readonly (readonly number[])[];
import txt from './demo-text';
const LABELS = txt.aspects;
/** The lowest continuity order over the curve's joints, from continuityAt. */
function lowestOrder(curve: Curve): number {
  let k = 2;
  for (let i = 1; i < curve.segments; i++) k = Math.min(k, continuityAt(curve, i / curve.segments, 1e-6).k);
  return k;
}
interface Shown {
  /** The curve's name in the catalogue (`names`). */
  name: keyof typeof txt.names;
  scheme: Scheme;
  curve: (p: Pts) => Curve;
}
const SHOWN: Record<(typeof ASPECTS)[number], Shown[]> = {
  interpolation: [
    {
      name: 'catmullRomThrough',
      scheme: 'catmullRom',
      curve: (p) => catmullRomSpline(p),
    },
    { name: 'bezierPulled', scheme: 'bezier', curve: (p) => bezierSpline(p) },
  ],
  complexity: [
    { name: 'lagrange', scheme: 'lagrange', curve: (p) => lagrangeCurve(p) },
    { name: 'catmullRom', scheme: 'catmullRom', curve: (p) => catmullRomSpline(p) },
  ],
  continuity: [
    { name: 'linear', scheme: 'linear', curve: (p) => linearSpline(p) },
    { name: 'catmullRom', scheme: 'catmullRom', curve: (p) => catmullRomSpline(p) },
    { name: 'natural', scheme: 'natural', curve: (p) => naturalSpline(p) },
  ],
  local: [
    { name: 'lagrange', scheme: 'lagrange', curve: (p) => lagrangeCurve(p) },
    { name: 'catmullRom', scheme: 'catmullRom', curve: (p) => catmullRomSpline(p) },
  ],
};

/** Efficiency vs. flexibility, as numbers of the curve: the degree is the work per point (Horner). */
function cost(c: Curve): string {
  return txt.cost(c.segments, c.degree);
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  main.style.paddingBottom = '56px';
  bullets(side, [...txt.bullets]);
  choices(side, ctx, 'aspect', txt.compare, LABELS);
  const { answer } = predict(side, ctx, {
    question: txt.question,
    guess: {
      key: 'guess',
      legend: txt.prediction,
      labels: txt.guesses,
    },
    verdict: (p) => (p.guess === '' ? txt.verdicts.none : txt.verdicts[p.guess]),
  });
  const answerText = el('p', '', answer);
  const panel = ctx.stage.panel(main, { bounds: { x: [-2.3, 2.3], y: [-1.3, 1.4] }, caption: txt.caption });
  // Under the panel it describes (the side holds the questions): the facts of each curve shown.
  const legend = el('ul', 'legend choosing-legend', main);
  legend.style.fontSize = '26px'; // the facts are the point of the slide: body size, not legend size
  legend.style.flexDirection = 'column';
  const s = surface();
  const polygon = new Polyline({ capacity: 7, width: 2, color: s.axis, opacity: 0.6 });
  // Each "before" ghost in its own scheme's colour, faint, and named in the legend.
  const ghosts = [0, 1].map(() => new CurveLine(300, { width: 3, opacity: 0.4 }));
  const lines = [0, 1, 2].map(() => new CurveLine(300, { width: 5 }));
  panel.add(polygon, ...ghosts, ...lines);

  const last = beforeChange(ctx, 'pts');
  pointHandles(panel, ctx, 'pts', {
    min: [-2.2, -1.2],
    max: [2.2, 1.3],
    color: color('key'),
    onPhase: last.phase,
  });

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
        fact = miss < 1e-3 ? txt.through : txt.misses(miss);
      } else if (p.aspect === 'complexity') {
        fact = cost(curves[i]!);
      } else if (p.aspect === 'continuity') {
        fact = txt.joints(lowestOrder(curves[i]!));
      } else {
        const m = movedBetween(c.curve(before), curves[i]!, 600, 0.02);
        fact = m.max <= 0.02 ? txt.dragAPoint : txt.moved(Math.round(100 * m.fraction));
      }
      facts.push(txt.fact(txt.names[c.name], fact));
    });
    // The legend is rebuilt only when what it says changes (not on every move of a drag).
    const ghostNames = p.aspect === 'local' ? list.map((c) => txt.before(txt.names[c.name])) : [];
    const said = [...facts, ...ghostNames].join('\n');
    if (said !== legendSays) {
      legendSays = said;
      legend.replaceChildren();
      facts.forEach((f, i) => {
        const li = el('li', '', legend);
        el('span', 'swatch', li).style.background = color(list[i]!.scheme);
        el('span', '', li, f);
      });
      ghostNames.forEach((f, i) => {
        const li = el('li', '', legend);
        const sw = el('span', 'swatch', li);
        sw.style.background = color(list[i]!.scheme);
        sw.style.opacity = '0.4';
        el('span', '', li, f);
      });
    }
    ghosts.forEach((g, i) => {
      if (p.aspect === 'local') g.setColor(color(list[i]!.scheme));
      g.setCurve(p.aspect === 'local' ? list[i]!.curve(before) : null);
    });
    // The answer, measured: how much of each curve a 0.3 lift of p4 moves (movedBetween, from math).
    const lifted = p.pts.map((q, i) => (i === 3 ? [q[0]!, q[1]! + 0.3] : q));
    const share = (make: (q: Pts) => Curve): number =>
      Math.round(100 * movedBetween(make(p.pts), make(lifted), 601, 1e-6).fraction);
    const text = txt.answer(share(lagrangeCurve), share(catmullRomSpline));
    if (answerText.textContent !== text) answerText.textContent = text;
    polygon.setPoints2(p.aspect === 'interpolation' ? p.pts : []);
    panel.setCaption(LABELS[p.aspect]);
    panel.describe(txt.describe(LABELS[p.aspect], facts));
    panel.invalidate();
  };
  ctx.onParams(update);
  update();
}
