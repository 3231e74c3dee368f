import { bezierSpline, continuityAt, enforceJoint, type Continuity } from '../../math';
import { Arrow } from '../../scene/marks/arrow';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import { Formula, num as fmt } from '../../scene/formula/formula';
import { Polyline } from '../../scene/marks/polyline';
import { color, surface } from '../../scene/theme';
import { choices } from '../kit/controls';
import { bullets, el, readout, split } from '../kit/layout';
import { predict } from '../kit/predict';
import { pointHandles } from '../kit/point-handles';
import { WorldLabel } from '../kit/world-label';
import { equalUTicks } from '../kit/equal-u';
import { TANGENT_SCALE } from '../kit/tangent-rig';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import '../catmull-rom/style.css'; // the predict box under the panel
import './style.css';
import { bezierG1 } from './exercise';
import { exercise } from '../kit/exercise/panel';
import { copyAs, curveItems } from '../kit/copy-as';
import txt from './demo-text';
import kitText from '../kit/text';

/** Index of the joint p4 and of its neighbours p3, p5 in the 7 controls. */
const J = 3;
const BOUNDS = { x: [-2, 2], y: [-1.1, 1.1] } as const;
/**
 * The smallest angle between the two tangents flagged as a kink: below it no eye sees a corner in a
 * curve drawn 5 px wide (1.1° was flagged before), so the joint is called G1 "to the eye".
 */
export const KINK_DEGREES = 3;
/** The verdict at the joint in words, from continuityAt and the angle between the tangents. */
export function jointVerdict(
  c: Continuity,
  degrees = angleBetween(c.left[1]!, c.right[1]!),
): { short: string; long: string; kink: boolean } {
  if (c.k >= 1) return { short: txt.c1Short, long: txt.c1Long, kink: false };
  if (c.g1) return { short: txt.g1Short, long: txt.g1Long, kink: false };
  if (c.k >= 0 && degrees < KINK_DEGREES) return { short: '', long: txt.noKink(KINK_DEGREES), kink: false };
  return { short: txt.kinkShort, long: txt.kinkLong, kink: true };
}
/** Angle in degrees between two vectors (0 when either is zero). */
export function angleBetween(a: readonly number[], b: readonly number[]): number {
  const la = Math.hypot(...a);
  const lb = Math.hypot(...b);
  if (!(la > 0 && lb > 0)) return 0;
  const c = a.reduce((s, x, i) => s + x * b[i]!, 0) / (la * lb);
  return (Math.acos(Math.max(-1, Math.min(1, c))) * 180) / Math.PI;
}

const GUESSES = txt.guesses;

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const panel = ctx.stage.panel(main, {
    bounds: BOUNDS,
    caption: txt.caption(kitText.tangentNote),
  });
  bullets(side, [...txt.bullets]);
  choices(side, ctx, 'joint', txt.joint, {
    ...txt.joints,
  });
  const verdict = el('p', '', side);
  verdict.style.fontWeight = '700';
  const legend = el('p', '', side);
  el('span', '', legend, txt.endOf1).style.color = color('hermite');
  el('span', '', legend, txt.separator);
  el('span', '', legend, txt.startOf2).style.color = color('accent');
  const angle = readout(side, txt.angle(KINK_DEGREES));
  const speed = readout(side, txt.speed);
  // under the panel (wider than tall, so the room under its curve is free): the takeaway fits at 1920×1080
  const { answer } = predict(main, ctx, {
    question: txt.question,
    guess: { key: 'guess', legend: txt.prediction, labels: GUESSES },
    verdict: (p) => (p.guess === '' ? txt.verdicts.none : txt.verdicts[p.guess]),
  });
  // two formulas that share a line where it is wide enough and wrap where it is not (a phone, an
  // embed, print): one TeX line ran past its column
  const conditions = el('div', 'bc-conditions', answer);
  new Formula(conditions, `G^1:\\ p_3,\\,p_4,\\,p_5 \\text{${txt.texCollinear}}`, false);
  new Formula(conditions, `C^1:\\ p_4 - p_3 = p_5 - p_4`, false);

  const polygon = new Polyline({ capacity: 7, width: 3, color: surface().faint });
  const curve = new CurveLine(300, { width: 5, color: color('bezier') });
  const kink = new Dots({ capacity: 1, size: 44, ring: 5, color: color('lagrange') });
  const left = new Arrow({ width: 4, color: color('hermite') });
  const right = new Arrow({ width: 4, color: color('accent') });
  panel.add(polygon, curve, left, right, kink);
  const jointLabel = new WorldLabel(panel, '', color('lagrange'));
  const ticks = equalUTicks(panel, ctx, 'ticks', { parent: side, maxSegments: 2 });

  let cont: Continuity = continuityAt(bezierSpline(ctx.params.p), 0.5);
  const drawArrows = (): void => {
    const p4 = ctx.params.p[J]!;
    const head = 18 / Math.max(1e-6, panel.pixelsPerUnit());
    // Global P′ at the joint is 2 × the segment's 3(p4 − p3): P′/3 per segment is the polygon leg.
    const tipL = p4.map((x, k) => x + (TANGENT_SCALE * cont.left[1]![k]!) / 2);
    const tipR = p4.map((x, k) => x + (TANGENT_SCALE * cont.right[1]![k]!) / 2);
    left.set(p4, tipL, head);
    right.set(p4, tipR, head);
    panel.invalidate();
  };
  panel.onLayout(drawArrows);

  let lastMode = ctx.params.joint;
  const update = (): void => {
    const { p, joint } = ctx.params;
    if (joint !== lastMode) {
      lastMode = joint;
      if (joint !== 'free') return ctx.set({ p: enforceJoint(p, J - 1, joint) }, { commit: true });
    }
    const spline = bezierSpline(p);
    cont = continuityAt(spline, 0.5);
    curve.setCurve(spline);
    ticks.set(spline);
    polygon.setPoints2(p);
    const deg = angleBetween(cont.left[1]!, cont.right[1]!);
    const v = jointVerdict(cont, deg);
    const l = Math.hypot(...cont.left[1]!);
    const ratio = l > 1e-9 ? Math.hypot(...cont.right[1]!) / l : 0;
    kink.visible = v.kink || (cont.g1 && cont.k < 1);
    kink.setColor(cont.g1 ? color('accent') : color('lagrange'));
    kink.setPoints2([p[J]!]);
    jointLabel.el.style.color = cont.g1 ? color('accent') : color('lagrange');
    // below p4, clear of its handle tag
    jointLabel.set([p[J]![0]!, p[J]![1]! - 0.3], v.short);
    verdict.textContent = txt.atP4(v.long);
    verdict.style.color = v.kink || (cont.g1 && cont.k < 1) ? jointLabel.el.style.color : '';
    angle.set(`${fmt(deg, 1)}°`);
    speed.set(fmt(ratio));
    drawArrows();
    panel.describe(txt.describe(`(${fmt(p[J]![0]!)}, ${fmt(p[J]![1]!)})`, v.long, fmt(deg, 1), fmt(ratio)));
  };

  pointHandles(panel, ctx, 'p', {
    min: [BOUNDS.x[0], BOUNDS.y[0]],
    max: [BOUNDS.x[1], BOUNDS.y[1]],
    color: (i) => (i % 3 === 0 ? color('bezier') : color('key')),
    rule: (next, moved, before) => enforceJoint(next, moved, ctx.params.joint, before[J]),
  });
  exercise(side, ctx, bezierG1);
  copyAs(side, () => curveItems(bezierSpline(ctx.params.p)));
  ctx.onParams(update);
  update();
}
