import { HERMITE, hermiteSpline, powerBasis } from '../math';
import { CurveLine } from '../scene/curve-line';
import { Dots } from '../scene/dots';
import { Formula, bmatrix, num } from '../scene/formula';
import { color } from '../scene/theme';
import { slider } from './kit/controls';
import { split } from './kit/layout';
import { equalUTicks } from './kit/equal-u';
import { TANGENT_NOTE, tangentRig } from './kit/tangent-rig';
import type slide from './hermite-matrix';
import type { SlideContext, SlideInstance } from './types';
import './hermite.css';

const B = { x: [-2.6, 2.6] as const, y: [-1.8, 1.8] as const };

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root, 'wide');
  const panel = ctx.stage.panel(main, { bounds: B, caption: `Composite Hermite curve sharing p′2 at the joint; ${TANGENT_NOTE}` });
  const whole = new CurveLine(300, { width: 4, color: color('hermite'), opacity: 0.35 });
  const part = new CurveLine(150, { width: 6, color: color('hermite') });
  const dot = new Dots({ capacity: 1, size: 20, color: color('object') });
  panel.add(whole, part, dot);
  tangentRig(panel, ctx, { points: 'p', tangents: 't', bounds: B, pointLabels: ['p1', 'p2', 'p3'], tangentLabels: ['p′1', 'p′2', 'p′3'] });

  new Formula(side, 'P(u) = U^T M B, \\quad B = \\begin{bmatrix} p_i \\\\ p_{i+1} \\\\ p\'_i \\\\ p\'_{i+1} \\end{bmatrix}');
  slider(side, ctx, 'seg', { label: 'Segment i', format: (v) => `p${v} → p${v + 1}` });
  slider(side, ctx, 'u', { label: 'Parameter u' });
  const uRow = new Formula(side, '', true, 'hermite-eqs');
  const mb = new Formula(side, '', true, 'hermite-eqs');
  const result = new Formula(side, '', true, 'hermite-eqs');
  const ticks = equalUTicks(panel, ctx, 'ticks', { parent: side, maxSegments: 2 });

  const update = (): void => {
    const { p, t, seg, u } = ctx.params;
    const curve = hermiteSpline(p, t);
    whole.setCurve(curve);
    ticks.set(curve);
    const i = seg - 1;
    const n = curve.segments;
    part.setCurveRange(curve, i / n, (i + 1) / n);
    // B of segment i as the math layer stores it: [p_i, p_{i+1}, p′_i, p′_{i+1}] (local u).
    const G = curve.hermiteGeometry(i);
    const P = curve.at((i + u) / n);
    dot.setPoints([P[0]!, P[1]!, 0]);
    uRow.set(`U^T = ${bmatrix([powerBasis(u)])}`);
    const k = seg;
    const names = [`p_${k}`, `p_${k + 1}`, `p'_${k}`, `p'_${k + 1}`];
    mb.set(
      `M = ${bmatrix(HERMITE.map((r) => r.map((v) => String(v))))} \\quad B = ${bmatrix(G.map((g) => [g[0]!, g[1]!]))}\\begin{matrix}${names.join('\\\\')}\\end{matrix}`,
    );
    result.set(`P(${num(u)}) = U^T M B = (${num(P[0]!)},\\ ${num(P[1]!)})`);
    panel.describe(
      `Two Hermite segments through p1, p2, p3 sharing the tangent at p2. Segment ${seg}, from p${seg} to p${seg + 1}, is highlighted; at u = ${u.toFixed(2)} it is at (${num(P[0]!)}, ${num(P[1]!)}).`,
    );
    panel.invalidate();
  };
  ctx.onParams(update);
  update();
}
