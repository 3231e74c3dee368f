import { BEZIER, c1Partner, c2Targets, circularArcs, continuityAt, curvatureCombInto, matrixTimesPoints, piecewiseCubic, type Curve } from '../math';
import { CurveLine } from '../scene/curve-line';
import { Polyline } from '../scene/polyline';
import { color, surface } from '../scene/theme';
import { button, slider } from './kit/controls';
import { el, readout, row, split } from './kit/layout';
import { pointHandles } from './kit/point-handles';
import { PRESETS, type Pts } from './continuity';
import type slide from './continuity';
import type { SlideContext, SlideInstance } from './types';

const L = 1.1;
 // arc length of each circular arc
const K1 = 1;
 // curvature of the first arc
const SNAP = 0.08;
 // a dragged point this close to "continuous" snaps there, so each order is reachable
const COMB = 300;
 // comb buffer capacity (samples)
const TEETH = 30;
 // teeth per segment: sparse enough to read as a comb
const A = [[-2, -0.6], [-1.6, 0.4], [-0.7, 0.5], [0, 0]] as const;
 // first cubic's Bézier controls

/**
 * Two circular arcs as one Curve over u in [0, 1]: the first ends at the origin heading +x with
 * curvature 1, the second starts at `start` heading `theta` with curvature `k2`. Same length, so
 * equal unit tangents mean equal P′ (C1), and equal curvature then means equal P″ (C2).
 */
const arcPair = (start: readonly number[], theta: number, k2: number): Curve =>
  circularArcs([
    { point: [0, 0], heading: 0, curvature: K1, length: L, anchor: 'end' },
    { point: start, heading: theta, curvature: k2, length: L },
  ]);
/** Two cubic Bézier segments: the fixed first one, and one starting with the dragged b0, b1, b2. */
function cubicPair(b: readonly (readonly number[])[]): Curve {
  const B: number[][] = [[...b[0]!], [...b[1]!], [...b[2]!], [1.9, -0.3]];
  return piecewiseCubic([A[0], B[0]!, B[3]!], [matrixTimesPoints(BEZIER, A), matrixTimesPoints(BEZIER, B)], 3);
}
const ORDER_NAMES = ['none (position jumps)', 'C0: position', 'C1: tangent', 'C2: curvature'];
/** Snap b0, b1, b2 to the positions that make the joint C0, C1, C2 when they are close. */
function snapCubic(b: Pts, i: number, q: number[]): Pts {
  const target = [A[3], c1Partner(A[2], A[3]), c2Targets(A[1], A[2], A[3]).p6][i]!;
  const near = Math.hypot(q[0]! - target[0], q[1]! - target[1]) < SNAP;
  return b.map((o, j) => (j === i ? (near ? [...target] : q) : o));
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  main.style.paddingBottom = '56px';
  const panels = row(main);
  panels.style.flexDirection = 'column'; // wide, short panels fit two curves that run left to right
  const box = { x: [-2.1, 2.1], y: [-1.8, 1.4] } as const;
  const arcs = ctx.stage.panel(panels, { bounds: { x: [-1.6, 1.6], y: [-1, 1.4] }, caption: 'Two circular arcs' });
  const cubics = ctx.stage.panel(panels, { bounds: box, caption: 'Two cubic segments' });
  const btns = el('div', 'continuity-presets', side);
  btns.style.display = 'flex';
  btns.style.gap = '10px';
  for (const k of Object.keys(PRESETS)) {
    const pr = PRESETS[k]!;
    button(btns, k, () => ctx.set({ start: pr.start, theta: pr.theta, k2: pr.k2, b: pr.b }, { commit: true }));
  }
  slider(side, ctx, 'theta', { label: 'Arc 2 tangent θ', format: (v) => `${v.toFixed(0)}°` });
  slider(side, ctx, 'k2', { label: 'Arc 2 curvature κ (arc 1: 1)' });
  const arcOut = readout(side, 'Arcs:');
  const arcJumps = readout(side, 'jumps');
  const cubOut = readout(side, 'Cubics:');
  const cubJumps = readout(side, 'jumps');

  const s = surface();
  const views = [arcs, cubics].map((panel, i) => {
    const comb = new Polyline({ capacity: COMB * 3, width: 2, color: s.faint });
    const one = new CurveLine(150, { width: 5, color: color(i ? 'bezier' : 'hermite') });
    const two = new CurveLine(150, { width: 5, color: color('natural') });
    const poly = new Polyline({ capacity: 7, width: 1.5, color: s.axis, opacity: 0.6 });
    panel.add(comb, poly, one, two);
    return { panel, comb, one, two, poly, buf: new Float32Array(COMB * 9) };
  });
  pointHandles(arcs, ctx, 'start', {
    label: () => 'arc 2 start',
    min: [-1.5, -1],
    max: [1.5, 1.3],
    color: color('natural'),
    step: 1.5 * SNAP, // an arrow key must be able to leave the snap zone
    constrain: (q) => (Math.hypot(q[0]!, q[1]!) < SNAP ? [0, 0] : q),
  });
  pointHandles(cubics, ctx, 'b', {
    label: (i) => `b${i}`,
    min: [-2.5, -2.5],
    max: [2.5, 2.5],
    color: color('natural'),
    step: 1.5 * SNAP,
    rule: (next, i, before) => snapCubic(before as Pts, i, next[i]!) as number[][],
  });

  const show = (v: (typeof views)[number], curve: Curve, out: typeof arcOut, jumps: typeof arcOut, what: string): string => {
    v.one.setCurveRange(curve, 0, 0.5 - 1e-9);
    v.two.setCurveRange(curve, 0.5, 1);
    // the teeth outside the bend: −κN, a quarter of κ long
    v.comb.setPoints(v.buf, curvatureCombInto(curve, TEETH, -0.25, v.buf, { layout: 'path' }));
    const c = continuityAt(curve, 0.5, 1e-6);
    const [j0, j1, j2] = c.jumps.map((j) => j.toFixed(2));
    out.set(ORDER_NAMES[c.k + 1]!);
    jumps.set(`P ${j0}, P′ ${j1}, P″ ${j2}`);
    const text = `${what} meet with ${ORDER_NAMES[c.k + 1]}: jumps in position ${j0}, tangent ${j1}, second derivative ${j2}.`;
    v.panel.describe(text);
    v.panel.invalidate();
    return text;
  };
  const update = (): void => {
    const p = ctx.params;
    // θ within a degree and κ within one slider step count as matching: the slider cannot hit 1e-9.
    const theta = Math.abs(p.theta) < 1 ? 0 : (p.theta * Math.PI) / 180;
    const k2 = Math.abs(p.k2 - K1) < 0.025 ? K1 : p.k2;
    show(views[0]!, arcPair(p.start[0]!, theta, k2), arcOut, arcJumps, 'The two arcs');
    views[1]!.poly.setPoints2([...A, ...p.b, [1.9, -0.3]]);
    show(views[1]!, cubicPair(p.b), cubOut, cubJumps, 'The two cubics');
  };
  ctx.onParams(update);
  update();
}
