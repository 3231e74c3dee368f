import { Dots } from '../../scene/marks/dots';
import { Formula } from '../../scene/formula/formula';
import type { Panel } from '../../scene/panel/panel';
import { Polyline } from '../../scene/marks/polyline';
import { color, surface } from '../../scene/theme';
import { clockBar } from '../kit/clock-bar';
import { describeWhenStill } from '../kit/describe-still';
import { slider } from '../kit/controls';
import { el, readout, row } from '../kit/layout';
import { pointHandles } from '../kit/point-handles';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import './style.css';
import '../kit/world-label.css'; // builds .world-label labels itself

const CIRCLE = 240;
import txt from './demo-text';
/** |f| below this counts as "on the curve": a dragged point is never exactly on it. */
const ON_TOL = 0.03;
/** The unit circle's implicit function f(x, y) = x² + y² − 1 (0 on the curve). */
function implicitCircle(x: number, y: number): number {
  return x * x + y * y - 1;
}
/** Where the probe is, in the lecture's words: inside (f < 0), on (f ≈ 0) or outside (f > 0). */
function classify(f: number, tol = ON_TOL): 'inside' | 'on' | 'outside' {
  return Math.abs(f) <= tol ? 'on' : f < 0 ? 'inside' : 'outside';
}
/** The explicit branches y = ±√(1 − x²): none for |x| > 1, one at |x| = 1, two inside. */
function explicitBranches(x: number): number[] {
  const r = 1 - x * x;
  if (r < -1e-12) return [];
  if (Math.abs(r) <= 1e-12) return [0];
  const y = Math.sqrt(r);
  return [y, -y];
}
/** A column: formula on top, then the panel, then its controls. */
function column(
  parent: HTMLElement,
  panel: (p: HTMLElement) => Panel,
  tex: string,
  pros: readonly [string, string][],
): { panel: Panel; below: HTMLElement } {
  const p = panel(parent);
  const f = new Formula(p.el, tex);
  p.el.insertBefore(f.el, p.view);
  // The lecture's pros and cons of the form, under its formula: + good at, − bad at.
  const list = el('ul', 'repr-pros');
  for (const [sign, text] of pros) {
    const li = el('li', sign === '+' ? 'repr-pro' : 'repr-con', list);
    el('span', 'repr-sign', li, sign === '+' ? '+' : '−').setAttribute(
      'aria-label',
      sign === '+' ? txt.good : txt.bad,
    );
    li.append(text);
  }
  p.el.insertBefore(list, p.view);
  const below = el('div', 'repr-controls', p.el);
  below.style.height = '150px'; // equal boxes under the three panels keep the circles the same size
  return { panel: p, below };
}
/** A text label fixed at a world point of a 2-D panel (follows resizes). */
function pin(panel: Panel, text: string, at: readonly number[], colour: string): void {
  const label = el('span', 'world-label', panel.overlay, text);
  label.style.color = colour;
  label.setAttribute('aria-hidden', 'true');
  const place = (): void => {
    const [fx, fy] = panel.toBox(at);
    label.style.left = `${(fx * 100).toFixed(2)}%`;
    label.style.top = `${(fy * 100).toFixed(2)}%`;
  };
  panel.onLayout(place);
  place();
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const root = ctx.root;
  root.style.flexDirection = 'column';
  root.style.gap = '10px';
  root.style.paddingBottom = '56px'; // clear of the deck's toolbar (Reset, Copy link)
  const panels = row(root);
  const bounds = { x: [-1.45, 1.45], y: [-1.45, 1.45] } as const;
  const mk = (p: HTMLElement): Panel => ctx.stage.panel(p, { bounds });
  const ex = column(panels, mk, `\\text{${txt.tex.explicit}} ` + String.raw`y = \pm\sqrt{1 - x^2}`, [
    ['+', txt.explicitPros[0]!],
    ['−', txt.explicitPros[1]!],
  ]);
  const im = column(panels, mk, `\\text{${txt.tex.implicit}} ` + String.raw`x^2 + y^2 = 1`, [
    ['+', txt.implicitPros[0]!],
    ['−', txt.implicitPros[1]!],
  ]);
  const pa = column(panels, mk, `\\text{${txt.tex.parametric}} ` + String.raw`x = \cos u,\ y = \sin u`, [
    ['+', txt.parametricPros[0]!],
    ['+', txt.parametricPros[1]!],
  ]);

  const s = surface();
  const circlePts = Array.from({ length: CIRCLE + 1 }, (_, i) => {
    const a = (2 * Math.PI * i) / CIRCLE;
    return [Math.cos(a), Math.sin(a)];
  });
  const faintCircle = (): Polyline => {
    const l = new Polyline({ capacity: CIRCLE + 1, width: 3, color: s.faint, opacity: 0.6 });
    l.setPoints2(circlePts);
    return l;
  };

  // Explicit: y = +√ and y = −√ drawn as two separate functions of x.
  const upper = new Polyline({ capacity: CIRCLE + 1, width: 5, color: color('hermite') });
  const lower = new Polyline({ capacity: CIRCLE + 1, width: 5, color: color('natural') });
  const xs = Array.from({ length: CIRCLE + 1 }, (_, i) => -1 + (2 * i) / CIRCLE);
  upper.setPoints2(xs.map((x) => [x, explicitBranches(x)[0] ?? 0]));
  lower.setPoints2(xs.map((x) => [x, -(explicitBranches(x)[0] ?? 0)]));
  const xLine = new Polyline({ capacity: 2, width: 2, color: s.axis, opacity: 0.8 });
  const exDots = new Dots({ capacity: 2, size: 20, color: color('key') });
  ex.panel.add(upper, lower, xLine, exDots);
  pin(ex.panel, txt.upper, [-0.95, 1.25], color('hermite'));
  pin(ex.panel, txt.lower, [-0.95, -1.12], color('natural'));
  slider(ex.below, ctx, 'x', { label: 'x' });
  const exOut = readout(ex.below, 'y =');

  // Implicit: the sign of f at the probe; the level set through the probe shown faintly.
  const level = new Polyline({ capacity: CIRCLE + 1, width: 2, color: s.faint, opacity: 0.9 });
  const solid = new Polyline({ capacity: CIRCLE + 1, width: 5, color: color('key') });
  solid.setPoints2(circlePts);
  im.panel.add(level, solid);
  const imOut = readout(im.below, txt.fProbe);
  const imWhere = el('p', 'repr-verdict', im.below);
  pointHandles(im.panel, ctx, 'probe', {
    label: () => txt.probe,
    min: [-1.4, -1.4],
    max: [1.4, 1.4],
    color: color('object'),
  });

  // Parametric: the clock is u / 2π; points appear in order as u runs.
  const clock = ctx.stage.clock({ duration: 6, loop: true, autoplay: true, start: 0.4 });
  const swept = new Polyline({ capacity: CIRCLE + 2, width: 5, color: color('catmullRom') });
  const spoke = new Polyline({ capacity: 2, width: 2, color: s.axis, opacity: 0.8 });
  const gen = new Dots({ capacity: 49, size: 14, color: color('catmullRom') });
  const head = new Dots({ capacity: 1, size: 22, color: color('object') });
  pa.panel.add(faintCircle(), swept, spoke, gen, head);
  slider(pa.below, ctx, 'n', { label: txt.pointsPerTurn });
  const paOut = readout(pa.below, 'u =');
  clockBar(root, clock, 'u/2π');
  // The swept arc: the circle's points, fixed, then the head (cos u, sin u) in the slot after the
  // last one passed; a tick only moves the head and puts back the circle point it covered.
  const sweptBuf = new Float32Array((CIRCLE + 2) * 3);
  for (let i = 0; i <= CIRCLE; i++) {
    const a = (2 * Math.PI * i) / CIRCLE;
    sweptBuf[3 * i] = Math.cos(a);
    sweptBuf[3 * i + 1] = Math.sin(a);
  }
  let headSlot = -1;
  const genBuf = new Float32Array(gen.capacity * 3);
  const headBuf = new Float32Array(3);
  const spokeBuf = new Float32Array(6);
  /** How many of the n points u has generated so far (k = 0 at u = 0). */
  const generated = (u: number, n: number): number => {
    let k = 0;
    while (k < n && (2 * Math.PI * k) / n <= u + 1e-9) k++;
    return k;
  };

  const drawParametric = (t: number): void => {
    const u = 2 * Math.PI * t;
    const m = Math.floor(t * CIRCLE);
    if (headSlot >= 0 && headSlot <= CIRCLE) {
      const a = (2 * Math.PI * headSlot) / CIRCLE;
      sweptBuf[3 * headSlot] = Math.cos(a);
      sweptBuf[3 * headSlot + 1] = Math.sin(a);
    }
    headSlot = m + 1;
    const x = Math.cos(u);
    const y = Math.sin(u);
    sweptBuf[3 * headSlot] = x;
    sweptBuf[3 * headSlot + 1] = y;
    swept.setPoints(sweptBuf, m + 2);
    const n = ctx.params.n;
    const count = generated(u, n);
    for (let k = 0; k < count; k++) {
      const a = (2 * Math.PI * k) / n;
      genBuf[3 * k] = Math.cos(a);
      genBuf[3 * k + 1] = Math.sin(a);
    }
    gen.setPoints(genBuf, count);
    headBuf[0] = spokeBuf[3] = x;
    headBuf[1] = spokeBuf[4] = y;
    head.setPoints(headBuf, 1);
    spoke.setPoints(spokeBuf, 2);
    paOut.set(txt.paValue(u, x, y, count, n));
    pa.panel.invalidate();
  };
  const describeParametric = describeWhenStill(clock, pa.panel, (t) => {
    const u = 2 * Math.PI * t;
    const n = ctx.params.n;
    return txt.describeParametric(u, Math.cos(u), Math.sin(u), generated(u, n), n);
  });

  const update = (): void => {
    const p = ctx.params;
    // Explicit
    const ys = explicitBranches(p.x);
    xLine.setPoints([p.x, -1.45, 0, p.x, 1.45, 0]);
    exDots.setPoints2(ys.map((y) => [p.x, y]));
    let text: string;
    if (ys.length === 0) text = txt.exNone;
    else if (ys.length === 1) text = txt.exOne;
    else text = txt.exTwo(ys[0]!, ys[1]!);
    exOut.set(text);
    ex.panel.describe(txt.describeExplicit(p.x, text));
    ex.panel.invalidate();
    // Implicit
    const q = p.probe[0]!;
    const f = implicitCircle(q[0]!, q[1]!);
    const where = classify(f);
    const r = Math.sqrt(Math.max(0, f + 1));
    level.setPoints2(circlePts.map(([x, y]) => [x! * r, y! * r]));
    const sq = (v: number): string => (v < 0 ? `(${v.toFixed(2)})²` : `${v.toFixed(2)}²`);
    imOut.set(`${sq(q[0]!)} + ${sq(q[1]!)} − 1 = ${f.toFixed(2)}`);
    imWhere.textContent = where === 'on' ? txt.on : where === 'inside' ? txt.inside : txt.outside;
    imWhere.style.color =
      where === 'on' ? color('catmullRom') : where === 'inside' ? color('hermite') : color('lagrange');
    im.panel.describe(txt.describeImplicit(q[0]!, q[1]!, f, txt.where[where]));
    im.panel.invalidate();
    drawParametric(clock.t);
    describeParametric();
  };
  clock.onTick(drawParametric);
  ctx.onParams(update);
  update();
}
