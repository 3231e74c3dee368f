import { catmullRomSpline, continuityAt, type CatmullRomSpline, type Point } from '../../math';
import { Arrow } from '../../scene/marks/arrow';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import { Formula, num as fmt } from '../../scene/formula/formula';
import { Polyline } from '../../scene/marks/polyline';
import { color, surface } from '../../scene/theme';
import { button, choices, slider } from '../kit/controls';
import { bullets, el, readout, split } from '../kit/layout';
import { predict } from '../kit/predict';
import { pointHandles } from '../kit/point-handles';
import { N } from './slide';
import { equalUTicks } from '../kit/equal-u';
import { TANGENT_SCALE } from '../kit/tangent-rig';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import './style.css';
import { catmullRomBand } from './exercise';
import { exercise } from '../kit/exercise/panel';
import { copyAs, curveItems } from '../kit/copy-as';
import txt from './demo-text';
import kitText from '../kit/text';

const BOUNDS = { x: [-2.2, 2.2], y: [-1.2, 1.2] } as const;
/** The "cardinal" tension c of tools whose tangent is (1 − c)/2 · (p_{i+1} − p_{i−1}): c = 1 − 2s. */
export function cardinalTension(s: number): number {
  return 1 - 2 * s;
}
/** The spline of the slide's state: extrapolated ends, or the dragged extra points p0 and p_{n+1}. */
export function slideSpline(
  p: readonly Point[],
  s: number,
  ends: 'extrapolate' | 'extra points',
  extra: readonly Point[],
): CatmullRomSpline {
  return catmullRomSpline(p, {
    tension: s,
    ends: ends === 'extrapolate' ? 'extrapolate' : { before: extra[0]!, after: extra[1]! },
  });
}

const GUESSES = txt.guesses;

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const panel = ctx.stage.panel(main, {
    bounds: BOUNDS,
    caption: txt.caption(kitText.tangentNote),
  });
  bullets(side, [...txt.bullets]);
  new Formula(side, `p'_i = s\\,(p_{i+1} - p_{i-1})`);
  slider(side, ctx, 'seg', {
    label: txt.segment,
    format: (i) => txt.segmentValue(i),
  });
  slider(side, ctx, 's', { label: txt.tension });
  choices(side, ctx, 'ends', txt.ends, {
    extrapolate: txt.endsLabels.extrapolate,
    'extra points': txt.endsLabels.extra,
  });
  const others = readout(side, txt.otherTools);

  const chords = [0, 1].map(() => new Polyline({ capacity: 2, width: 3, color: surface().faint }));
  const curve = new CurveLine(400, { width: 4, color: color('catmullRom') });
  const segLine = new CurveLine(100, { width: 10, color: color('catmullRom'), opacity: 0.45 });
  const phantoms = new Dots({ capacity: 2, size: 16, ring: 3, color: surface().axis });
  const rings = new Dots({ capacity: 4, size: 44, ring: 4, color: color('accent') });
  const arrows = [0, 1].map(() => new Arrow({ width: 4, color: color('hermite') }));
  panel.add(...chords, segLine, curve, phantoms, rings, ...arrows);
  const ticks = equalUTicks(panel, ctx, 'ticks', {
    parent: side,
    maxSegments: N - 1,
    also: () => ctx.step >= 1 || ctx.print,
  });
  // under the panel: the panel is wider than tall, so the room below its curve is free
  const { answer } = predict(main, ctx, {
    question: txt.question,
    guess: { key: 'guess', legend: txt.prediction, labels: GUESSES },
    verdict: (p) => (p.guess === '' ? txt.verdicts.none : txt.verdicts[p.guess]),
  });
  const show = el('p', 'cr-answer-line', answer, txt.ticksBunch);
  button(show, txt.showS0, () => ctx.set({ s: 0 }, { commit: true }));
  ctx.onStep(() => ticks.refresh());

  // handles stay a little inside the panel, so that their 44 px targets stay on it
  const bounds = {
    min: [BOUNDS.x[0] + 0.1, BOUNDS.y[0] + 0.1],
    max: [BOUNDS.x[1] - 0.1, BOUNDS.y[1] - 0.1],
  };
  let spline = slideSpline(ctx.params.p, ctx.params.s, ctx.params.ends, ctx.params.extra);
  const drawArrows = (): void => {
    const { p, seg } = ctx.params;
    const head = 18 / Math.max(1e-6, panel.pixelsPerUnit());
    [seg - 1, seg].forEach((k, j) => {
      // tangents are in local u of one segment: the Hermite P′ of the lecture, at the deck's scale
      arrows[j]!.set(
        p[k]!,
        p[k]!.map((x, d) => x + TANGENT_SCALE * spline.tangents[k]![d]!),
        head,
      );
    });
    panel.invalidate();
  };
  panel.onLayout(drawArrows);

  let lastEnds = ctx.params.ends;
  const update = (): void => {
    const { p, s, seg, ends, extra } = ctx.params;
    if (ends !== lastEnds) {
      lastEnds = ends;
      // Start the extra points where the extrapolated ones were, so the curve does not jump.
      if (ends === 'extra points') {
        const inside = (q: Point): number[] =>
          q.map((x, d) => Math.min(bounds.max[d]!, Math.max(bounds.min[d]!, x)));
        return ctx.set({ extra: [inside(spline.before), inside(spline.after)] }, { commit: true });
      }
    }
    spline = slideSpline(p, s, ends, extra);
    curve.setCurve(spline);
    ticks.set(spline);
    const n = N - 1;
    segLine.setCurveRange(spline, (seg - 1) / n, seg / n);
    const ext = [spline.before, ...p, spline.after];
    rings.setPoints2(ext.slice(seg - 1, seg + 3));
    phantoms.setPoints2([spline.before, spline.after]);
    [seg - 1, seg].forEach((k, j) => chords[j]!.setPoints2([ext[k]!, ext[k + 2]!]));
    drawArrows();
    const names = [seg - 1, seg, seg + 1, seg + 2].map((i) => `p${i}`);
    // three.js multiplies (p2 − p0) by its tension: the same number as our s
    others.set(txt.others(fmt(s), fmt(cardinalTension(s))));
    const joints = Array.from({ length: n - 1 }, (_, i) => continuityAt(spline, (i + 1) / n));
    const c1 = joints.every((c) => c.k >= 1);
    panel.describe(txt.describe(fmt(s), seg, names, c1, ends === 'extrapolate'));
  };

  pointHandles(panel, ctx, 'p', { ...bounds, color: color('catmullRom') });
  pointHandles(panel, ctx, 'extra', {
    ...bounds,
    color: surface().axis,
    label: (i) => (i === 0 ? 'p0' : `p${N + 1}`),
    visible: (p) => p.ends === 'extra points',
  });
  exercise(side, ctx, catmullRomBand);
  copyAs(side, () => {
    const { p, s, ends, extra } = ctx.params;
    return curveItems(
      slideSpline(p, s, ends, extra),
      ends === 'extrapolate' ? { points: p, tension: s } : undefined,
    );
  });
  ctx.onParams(update);
  update();
}
