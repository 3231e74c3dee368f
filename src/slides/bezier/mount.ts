import { BEZIER, BEZIER_TO_HERMITE, HERMITE, bezierHodograph, bezierSpline, deCasteljau } from '../../math';
import { Arrow } from '../../scene/marks/arrow';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import { Formula, katexReady, num as fmt } from '../../scene/formula/formula';
import { Polyline } from '../../scene/marks/polyline';
import { color, surface } from '../../scene/theme';
import { slider, toggle } from '../kit/controls';
import { bullets, el, readout, split } from '../kit/layout';
import { entriesOf, entryFocus, light, taggedMatrix } from '../kit/matrix-entries';
import { partialMatrix, productSteps, stepEntry, sumTex } from '../kit/product-steps';
import { WorldLabel } from '../kit/world-label';
import { pointHandles } from '../kit/point-handles';
import { equalUTicks } from '../kit/equal-u';
// the deck's convention: P′(0)/3 = p2 − p1 runs exactly from p1 to p2
import { TANGENT_SCALE as ARROW_SCALE } from '../kit/tangent-rig';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import './style.css';
import { bezierPeak } from './exercise';
import { exercise } from '../kit/exercise/panel';
import { copyAs, curveItems } from '../kit/copy-as';
import txt from './demo-text';
import kitText from '../kit/text';

/** Barb length of the arrows in CSS px. */
const HEAD_PX = 18;
/** Slope dy/dx of a 2-D vector in words; "vertical" instead of ±Infinity or NaN. */
export function slopeText(v: readonly number[]): string {
  const [dx = 0, dy = 0] = v;
  if (Math.abs(dx) < 1e-9) return Math.abs(dy) < 1e-9 ? txt.slopeNone : txt.slopeVertical;
  return fmt(dy / dx);
}
/** Matrix products at the smallest size the hall reads (26 px), so three 4x4 matrices fit. */
function compact(f: Formula): Formula {
  f.el.style.fontSize = '26px';
  return f;
}
/** The hodograph panel's half-width, and the part of it the hodograph's largest control reaches. */
const HODO_BOX = 1.2;
const HODO_VIEW = 1;
type EntryTag = 'h' | 'c' | 'mb';
/** The Hermite geometry C·B row by row: what H's columns multiply. */
const HERMITE_TERMS = ['p1', 'p4', 'P′(0) = 3(p2 − p1)', 'P′(1) = 3(p4 − p3)'];
/**
 * Where Hermite term c sits in the picture: p1, p4, or the tip of the tangent arrow drawn at ⅓
 * (P′(0)/3 from p1 ends at p2; P′(1)/3 arriving at p4 starts at p3).
 */
function hermiteTerm(p: readonly (readonly number[])[], c: number): { at: readonly number[]; name: string } {
  const [p1, p2, p3, p4] = p as [readonly number[], readonly number[], readonly number[], readonly number[]];
  return [
    { at: p1, name: 'p1' },
    { at: p4, name: 'p4' },
    { at: p2, name: 'P′(0)' },
    { at: p3, name: 'P′(1)' },
  ][c]!;
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const panel = ctx.stage.panel(main, {
    bounds: { x: [-2, 2], y: [-1.1, 1.2] },
    caption: txt.caption(kitText.tangentNote),
  });
  // P(u) = Uᵀ H C B over the product it names (in the side column it pushed Copy as … off the slide)
  compact(new Formula(main, 'P(u) = U^T H\\,C\\,[p_1 \\cdots p_4]^T = U^T M_B\\,[p_1 \\cdots p_4]^T'));
  // the lecture's Hermite × conversion, and its product, the Bézier matrix, on one line (reflowed on
  // a narrow column: a factor a line, breaking between H and C and after the =)
  const product = compact(new Formula(main, ''));
  // the step-through of H × C: buttons, and the entry just built as its four products
  const steps = el('div', 'bezier-steps', main);
  productSteps(steps, ctx, 'k', 'H × C');
  const sum = compact(new Formula(steps, '', false));
  const showProduct = (): void => {
    const k = ctx.params.k;
    product.set(
      `\\underbrace{${taggedMatrix(HERMITE, 'h')}}_{\\displaystyle\\text{Hermite } H} \\allowbreak \\underbrace{${taggedMatrix(BEZIER_TO_HERMITE, 'c')}}_{\\displaystyle\\text{${txt.tex.conversion}} C} = \\underbrace{${partialMatrix(BEZIER, k, 'mb', 0)}}_{\\displaystyle\\text{Bézier } M_B}`,
    );
    sum.set(sumTex(HERMITE, BEZIER_TO_HERMITE, BEZIER, k < 16 ? k : 0, '(M_B)', 0));
    lightEntries();
  };
  const lightEntries = (): void => {
    const k = ctx.params.k;
    const at = k < 16 ? stepEntry(k) : null;
    const one = (tag: string, r: number, c: number): HTMLElement[] =>
      entriesOf(product.el, tag, r, 'row').filter((e) => e.dataset.entry === `${tag}-${r}-${c}`);
    const lit = at
      ? [
          ...entriesOf(product.el, 'h', at[0], 'row'),
          ...entriesOf(product.el, 'c', at[1], 'column'),
          ...one('mb', at[0], at[1]),
        ]
      : [];
    if (pointed) lit.push(...one(pointed.tag, pointed.r, pointed.c));
    // H's column c multiplies row c of C·B: the row of C that makes that Hermite term
    if (pointed?.tag === 'h') lit.push(...entriesOf(product.el, 'c', pointed.c, 'row'));
    light(product.el, lit);
    showPointed();
  };

  bullets(side, [...txt.bullets]);
  compact(
    new Formula(
      side,
      `\\begin{gathered} P(0) = p_1,\\; P(1) = p_4 \\\\ P'(0) = 3(p_2 - p_1),\\; P'(1) = 3(p_4 - p_3) \\end{gathered}`,
    ),
  );
  const t0 = readout(side, 'P′(0) =');
  slider(side, ctx, 'u', { label: 'u' });
  toggle(side, ctx, 'casteljau', txt.casteljau);

  const faint = surface().faint;
  const polygon = new Polyline({ capacity: 4, width: 3, color: faint });
  const curve = new CurveLine(200, { width: 5, color: color('bezier') });
  const level1 = new Polyline({ capacity: 3, width: 3, color: color('hermite'), opacity: 0.8 });
  const level2 = new Polyline({ capacity: 2, width: 3, color: color('catmullRom'), opacity: 0.9 });
  const levelDots = new Dots({ capacity: 5, size: 12, color: surface().axis });
  const point = new Dots({ capacity: 1, size: 20, color: color('object') });
  const arrow0 = new Arrow({ width: 4, color: color('accent') });
  const arrow1 = new Arrow({ width: 4, color: color('accent') });
  panel.add(polygon, curve, level1, level2, levelDots, arrow0, arrow1, point);
  const ticks = equalUTicks(panel, ctx, 'ticks', { parent: side, maxSegments: 1 });
  const lab0 = new WorldLabel(panel, 'P′(0)', color('accent'));
  const lab1 = new WorldLabel(panel, 'P′(1)', color('accent'));
  const labU = new WorldLabel(panel, 'P(u)', color('object'));
  // de Casteljau's levels by name: q1..q3 interpolate the controls, r1, r2 the q's, P(u) the r's
  const levelLabels = [
    ...['q1', 'q2', 'q3'].map((t) => new WorldLabel(panel, t, color('hermite'))),
    ...['r1', 'r2'].map((t) => new WorldLabel(panel, t, color('catmullRom'))),
  ];
  for (const l of levelLabels) l.el.classList.add('bezier-level-label');

  // The hodograph: P′(u) as a curve of its own, a quadratic Bézier with controls 3(p2 − p1), 3(p3 − p2), 3(p4 − p3)
  const hodo = ctx.stage.panel(side, {
    bounds: { x: [-HODO_BOX, HODO_BOX], y: [-HODO_BOX, HODO_BOX] },
    caption: txt.hodoCaption,
    className: 'bezier-hodograph',
  });
  const hodoAxes = new Polyline({ capacity: 5, width: 2, color: faint });
  const hodoPolygon = new Polyline({ capacity: 3, width: 3, color: faint });
  const hodoCurve = new CurveLine(100, { width: 5, color: color('accent') });
  const hodoArrow = new Arrow({ width: 4, color: color('object') });
  const hodoEnds = new Dots({ capacity: 3, size: 12, color: surface().axis });
  hodo.add(hodoAxes, hodoPolygon, hodoCurve, hodoArrow, hodoEnds);
  const hodoLabel = new WorldLabel(hodo, 'P′(u)', color('object'));
  const hodoZero = new WorldLabel(hodo, 'O', surface().text);

  // Pointing at an entry lights the geometric term it multiplies: H's column c multiplies the
  // Hermite term c of C·B (p1, p4, P′(0), P′(1)); C's and M_B's column c multiply the point p_{c+1}.
  const ring = new Dots({ capacity: 1, size: 46, ring: 5, color: color('object') });
  panel.add(ring);
  const ringLabel = new WorldLabel(panel, '', color('object'));
  let pointed: { tag: EntryTag; r: number; c: number } | null = null;
  const showPointed = (): void => {
    ring.visible = pointed !== null;
    ringLabel.setVisible(pointed !== null);
    if (!pointed) return panel.invalidate();
    const p = ctx.params.p;
    const { tag, r, c } = pointed;
    const { at, name } = tag === 'h' ? hermiteTerm(p, c) : { at: p[c]!, name: `p${c + 1}` };
    const weight = tag === 'h' ? HERMITE[r]![c]! : tag === 'c' ? BEZIER_TO_HERMITE[r]![c]! : BEZIER[r]![c]!;
    ring.setPoints2([at]);
    ringLabel.set([at[0]!, at[1]! - 0.26], `${name} × ${fmt(weight, 0).replace('-', '−')}`);
    panel.invalidate();
  };
  const focusOn =
    (tag: EntryTag) =>
    (e: readonly [number, number] | null): void => {
      pointed = e ? { tag, r: e[0], c: e[1] } : null;
      lightEntries();
    };
  const off = [
    entryFocus(product.el, 'h', (r, c) => txt.hEntry(r + 1, c + 1, HERMITE_TERMS[c]!), focusOn('h')),
    entryFocus(product.el, 'c', (r, c) => txt.cEntry(r + 1, c + 1, HERMITE_TERMS[r]!), focusOn('c')),
    entryFocus(product.el, 'mb', (r, c) => txt.mbEntry(r + 1, c + 1), focusOn('mb')),
  ];
  ctx.onParams(showProduct);
  showProduct();
  void katexReady().then(showProduct); // a first typesetting replaces the entries: light them again

  let spline = bezierSpline(ctx.params.p);
  const drawArrows = (): void => {
    const p = ctx.params.p;
    const head = HEAD_PX / Math.max(1e-6, panel.pixelsPerUnit());
    const d0 = spline.derivative(0);
    const d1 = spline.derivative(1);
    // P′(0) starts at p1; P′(1) is drawn arriving at p4, the direction the curve comes in from.
    const tip0 = p[0]!.map((x, i) => x + ARROW_SCALE * d0[i]!);
    const tail1 = p[3]!.map((x, i) => x - ARROW_SCALE * d1[i]!);
    arrow0.set(p[0]!, tip0, head);
    arrow1.set(tail1, p[3]!, head);
    // labels near the curve's ends, clear of de Casteljau's dots at the middle of the legs
    lab0.set(tip0.map((x, i) => 0.3 * x + 0.7 * p[0]![i]!));
    lab1.set(tail1.map((x, i) => 0.3 * x + 0.7 * p[3]![i]!));
    panel.invalidate();
  };
  panel.onLayout(drawArrows);

  const drawHodograph = (): void => {
    const { p, u } = ctx.params;
    const ctl = bezierHodograph(p).controls;
    // drawn scaled by 1/r into the panel's fixed view: r fits its controls (their hull holds the
    // curve) and the origin; the hodograph of scaled controls is the scaled hodograph (it is linear)
    const r = Math.max(1e-9, ...ctl.map((q) => Math.max(Math.abs(q[0]!), Math.abs(q[1]!)))) / HODO_VIEW;
    const h = bezierHodograph(p.map((q) => q.map((x) => x / r)));
    hodoAxes.setPoints([-HODO_BOX, 0, 0, HODO_BOX, 0, 0, 0, 0, 0, 0, -HODO_BOX, 0, 0, HODO_BOX, 0]);
    hodoPolygon.setPoints2(h.controls);
    hodoCurve.setCurve(h);
    hodoEnds.setPoints2(h.controls);
    const d = bezierHodograph(p).at(u);
    const shown = h.at(u);
    hodoArrow.set([0, 0], shown, 14 / Math.max(1e-6, hodo.pixelsPerUnit()));
    hodoLabel.set(shown, `P′(${fmt(u)})`);
    hodoZero.set([-0.14, -0.2]); // below-left of the origin: the arrow's label sits above-right of its tip
    hodo.describe(
      txt.describeHodograph(
        `(${fmt(ctl[0]![0]!)}, ${fmt(ctl[0]![1]!)})`,
        `(${fmt(ctl[2]![0]!)}, ${fmt(ctl[2]![1]!)})`,
        fmt(u),
        `(${fmt(d[0]!)}, ${fmt(d[1]!)})`,
        fmt(Math.hypot(d[0]!, d[1]!)),
      ),
    );
    hodo.invalidate();
  };
  hodo.onLayout(drawHodograph);

  const update = (): void => {
    const { p, u, casteljau } = ctx.params;
    spline = bezierSpline(p);
    curve.setCurve(spline);
    ticks.set(spline);
    polygon.setPoints2(p);
    const levels = deCasteljau(p, u);
    const [l1, l2, pu] = [levels[1]!, levels[2]!, levels[3]![0]!];
    const onCurve = spline.at(u);
    level1.visible = level2.visible = levelDots.visible = casteljau;
    level1.setPoints2(l1);
    level2.setPoints2(l2);
    levelDots.setPoints2([...l1, ...l2]);
    point.setPoints2([onCurve]);
    labU.set(onCurve, `P(${fmt(u)})`);
    [...l1, ...l2].forEach((q, k) => {
      levelLabels[k]!.setVisible(casteljau);
      // below the point (the level's line runs through it sideways): clear of P(u) above the curve
      levelLabels[k]!.set([q[0]!, q[1]! - 0.12]);
    });
    drawHodograph();
    drawArrows();
    const d0 = spline.derivative(0);
    t0.set(txt.tangentAt0(`(${fmt(d0[0]!)}, ${fmt(d0[1]!)})`, slopeText(d0)));
    const gap = Math.hypot(pu[0]! - onCurve[0]!, pu[1]! - onCurve[1]!);
    panel.describe(
      txt.describe(
        `(${fmt(p[0]![0]!)}, ${fmt(p[0]![1]!)})`,
        `(${fmt(p[3]![0]!)}, ${fmt(p[3]![1]!)})`,
        `(${fmt(d0[0]!)}, ${fmt(d0[1]!)})`,
        fmt(u),
        `(${fmt(onCurve[0]!)}, ${fmt(onCurve[1]!)})`,
      ) + (casteljau ? txt.casteljauLands(gap < 1e-9 ? null : fmt(gap, 4)) : txt.end),
    );
  };

  pointHandles(panel, ctx, 'p', {
    min: [-2, -1.1],
    max: [2, 1.2],
    color: (i) => (i === 0 || i === 3 ? color('bezier') : color('key')),
  });
  exercise(side, ctx, bezierPeak);
  copyAs(side, () => curveItems(bezierSpline(ctx.params.p)));
  ctx.onParams(update);
  update();
  return { dispose: () => off.forEach((f) => f()) };
}
