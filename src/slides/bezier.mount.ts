import { BEZIER, BEZIER_TO_HERMITE, HERMITE, bezierSpline, deCasteljau } from '../math';
import { Arrow } from '../scene/arrow';
import { CurveLine } from '../scene/curve-line';
import { Dots } from '../scene/dots';
import { Formula, bmatrix, num as fmt } from '../scene/formula';
import { Polyline } from '../scene/polyline';
import { color, surface } from '../scene/theme';
import { slider, toggle } from './kit/controls';
import { bullets, readout, split } from './kit/layout';
import { WorldLabel } from './kit/world-label';
import { pointHandles } from './kit/point-handles';
import { equalUTicks } from './kit/equal-u';
// the deck's convention: P′(0)/3 = p2 − p1 runs exactly from p1 to p2
import { TANGENT_NOTE, TANGENT_SCALE as ARROW_SCALE } from './kit/tangent-rig';
import type slide from './bezier';
import type { SlideContext, SlideInstance } from './types';
import { bezierPeak } from './exercises/curves';
import { exercise } from './kit/exercise';

/** Barb length of the arrows in CSS px. */
const HEAD_PX = 18;
/** Slope dy/dx of a 2-D vector in words; "vertical" instead of ±Infinity or NaN. */
export function slopeText(v: readonly number[]): string {
  const [dx = 0, dy = 0] = v;
  if (Math.abs(dx) < 1e-9) return Math.abs(dy) < 1e-9 ? 'none (p1 = p2)' : 'vertical';
  return fmt(dy / dx);
}
/** Matrix products at the smallest size the hall reads (26 px), so three 4x4 matrices fit. */
function compact(f: Formula): Formula {
  f.el.style.fontSize = '26px';
  return f;
}
const M = (m: readonly (readonly number[])[]): string => bmatrix(m, 0);

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const panel = ctx.stage.panel(main, {
    bounds: { x: [-2, 2], y: [-1.1, 1.2] },
    caption: `Control polygon and curve; ${TANGENT_NOTE}: P′(0)/3, P′(1)/3`,
  });
  compact(
    new Formula(
      main,
      `P(u) = \\begin{bmatrix} u^3 & u^2 & u & 1 \\end{bmatrix} ${M(HERMITE)} ${M(BEZIER_TO_HERMITE)} \\begin{bmatrix} p_1 \\\\ p_2 \\\\ p_3 \\\\ p_4 \\end{bmatrix}`,
    ),
  );

  bullets(side, [
    'Four control points instead of end points and tangents',
    'p1 and p4 are on the curve; p2 and p3 are off it',
  ]);
  compact(
    new Formula(
      side,
      `\\begin{gathered} P(0) = p_1,\\; P(1) = p_4 \\\\ P'(0) = 3(p_2 - p_1),\\; P'(1) = 3(p_4 - p_3) \\end{gathered}`,
    ),
  );
  compact(
    new Formula(
      side,
      `P(u) = U^T ${M(BEZIER)} \\begin{bmatrix} p_1 \\\\ p_2 \\\\ p_3 \\\\ p_4 \\end{bmatrix}`,
    ),
  );
  const t0 = readout(side, 'P′(0) =');
  const slope = readout(side, 'slope at u = 0: dy/dx =');
  slider(side, ctx, 'u', { label: 'u' });
  toggle(side, ctx, 'casteljau', 'de Casteljau construction at u');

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
    drawArrows();
    const d0 = spline.derivative(0);
    t0.set(`(${fmt(d0[0]!)}, ${fmt(d0[1]!)})`);
    slope.set(slopeText(d0));
    const gap = Math.hypot(pu[0]! - onCurve[0]!, pu[1]! - onCurve[1]!);
    panel.describe(
      `Bézier curve from p1 (${fmt(p[0]![0]!)}, ${fmt(p[0]![1]!)}) to p4 (${fmt(p[3]![0]!)}, ${fmt(p[3]![1]!)}); ` +
        `it leaves p1 towards p2 with P′(0) = (${fmt(d0[0]!)}, ${fmt(d0[1]!)}), three times p2 − p1, and arrives at p4 from the direction of p3. ` +
        `At u = ${fmt(u)} the curve is at (${fmt(onCurve[0]!)}, ${fmt(onCurve[1]!)})` +
        (casteljau
          ? `; de Casteljau's three rounds of interpolation land ${gap < 1e-9 ? 'exactly' : fmt(gap, 4) + ' away'} on it.`
          : '.'),
    );
  };

  pointHandles(panel, ctx, 'p', {
    min: [-2, -1.1],
    max: [2, 1.2],
    color: (i) => (i === 0 || i === 3 ? color('bezier') : color('key')),
  });
  exercise(side, ctx, bezierPeak);
  ctx.onParams(update);
  update();
}
