import { catmullRomSpline, type Curve } from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import { Formula, bmatrix } from '../../scene/formula/formula';
import type { Panel } from '../../scene/panel/panel';
import { Plot } from '../../scene/plot/plot';
import { Polyline } from '../../scene/marks/polyline';
import { farthest, fitToSphere } from '../../scene/panel/sphere-fit';
import { color, surface } from '../../scene/theme';
import { slider } from '../kit/controls';
import { bullets, el, row, split } from '../kit/layout';
import { pointHandles } from '../kit/point-handles';
import { R } from './slide';
import { copyAs, curveItems } from '../kit/copy-as';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import '../kit/world-label.css'; // builds .world-label labels itself
import './style.css';
import txt from './demo-text';

const GRID = 5;
/** Room round the fitted sphere for the dots drawn at its edge (a handle, the moving point). */
const FIT_MARGIN = 1.06;
/** Inside a panel's box, a little in from its edges (fractions 0..1); `top`: room above for the label. */
const inBox = ([fx, fy]: [number, number], top = 0.03): boolean =>
  fx >= 0.03 && fx <= 0.97 && fy >= top && fy <= 0.97;
/** A world label stands 1.3 of its height above its point (kit/world-label.css): about this many px. */
const LABEL_RISE = 48;
/**
 * A label at the end `at` of an axis from `from`, following orbit and resize. Where the end is out of
 * the panel (a camera fitted close, on a phone) it stands at the last point of the axis still in
 * view, so the axis keeps its name; it never spills onto the next panel.
 */
function pin(
  panel: Panel,
  text: string,
  from: readonly number[],
  at: readonly number[],
  colour: string,
): void {
  const label = el('span', 'world-label', panel.overlay, text);
  label.style.color = colour;
  label.setAttribute('aria-hidden', 'true');
  const along = (k: number): number[] => at.map((v, i) => from[i]! + k * (v - from[i]!));
  const place = (): void => {
    const top = Math.max(0.03, LABEL_RISE / panel.layoutSize().height);
    let f = panel.toBox(at);
    if (!inBox(f, top) && inBox(panel.toBox(from), top)) {
      let lo = 0;
      let hi = 1;
      for (let i = 0; i < 20; i++) {
        const mid = (lo + hi) / 2;
        if (inBox(panel.toBox(along(mid)), top)) lo = mid;
        else hi = mid;
      }
      f = panel.toBox(along(lo));
    }
    const [fx, fy] = f;
    label.hidden = !inBox(f, top);
    label.style.left = `${(fx * 100).toFixed(2)}%`;
    label.style.top = `${(fy * 100).toFixed(2)}%`;
  };
  panel.onLayout(place);
  place();
}
/** Floor grid on y = −R as one polyline (each line drawn there and back, so no diagonals). */
function floorGrid(): number[] {
  const pts: number[] = [];
  for (let i = 0; i <= GRID; i++) {
    const c = -R + (2 * R * i) / GRID;
    pts.push(c, -R, -R, c, -R, R, c, -R, -R);
  }
  pts.push(-R, -R, -R);
  for (let i = 0; i <= GRID; i++) {
    const c = -R + (2 * R * i) / GRID;
    pts.push(-R, -R, c, R, -R, c, -R, -R, c);
  }
  return pts;
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root, 'narrow');
  main.style.paddingBottom = '56px'; // clear of the deck's toolbar
  const panels = row(main);
  const view = ctx.stage.panel(panels, {
    kind: '3d',
    eye: [3.9, 2.5, 5.0],
    caption: txt.viewCaption,
    className: 'space-curve-view',
  });
  view.el.style.flex = '1.35'; // the 3-D view needs the width more than the graphs
  const plot = new Plot(ctx.stage, panels, {
    x: [0, 1],
    y: [-R, R],
    xLabel: 'u',
    yLabel: 'P(u)',
    yTicks: [-1, -0.5, 0, 0.5, 1],
    caption: 'x(u), y(u), z(u)',
  });

  new Formula(side, String.raw`P = P(u) = (x, y, z)`);
  new Formula(side, String.raw`x = P_x(u),\ y = P_y(u),\ z = P_z(u)`);
  new Formula(side, String.raw`0.0 \le u \le 1.0`);
  slider(side, ctx, 'u', { label: 'u', format: (v) => v.toFixed(3) });
  const live = new Formula(side, '');
  bullets(side, txt.bullets);

  const s = surface();
  const axisColour = [color('lagrange'), color('bezier'), color('hermite')];
  const names = ['x', 'y', 'z'];
  const floor = new Polyline({ capacity: 4 * (GRID + 1) * 3, width: 1.5, color: s.grid });
  floor.setPoints(floorGrid());
  const axes = names.map((_, k) => {
    const a = new Polyline({ capacity: 2, width: 3, color: axisColour[k] });
    const end = [-R, -R, -R];
    end[k] = R + 0.25;
    a.setPoints([-R, -R, -R, ...end]);
    pin(view, names[k]!, [-R, -R, -R], end, axisColour[k]!);
    return a;
  });
  const path = new CurveLine(300, { width: 5, color: color('catmullRom') });
  const drop = new Polyline({ capacity: 2, width: 2, color: s.axis, opacity: 0.8 });
  const keyDots = new Dots({ capacity: 6, size: 12, color: color('key') });
  const mover = new Dots({ capacity: 1, size: 22, color: color('object') });
  const shadow = new Dots({ capacity: 1, size: 12, color: s.axis });
  view.add(floor, ...axes, path, drop, keyDots, shadow, mover);

  let curve: Curve = catmullRomSpline(ctx.params.keys);
  const coord = (k: number) => (u: number) => curve.at(u)[k] ?? 0;
  names.forEach((n, k) => plot.fn(`${n}(u)`, axisColour[k]!, coord(k), 200, 4));

  // Reflowed (a phone, a narrow frame), the view is square and its camera fitted to the sphere round
  // the orbit's centre that holds the points and the curve, so the curve fills the panel and the
  // handles are a finger apart; on the projector the camera stays at the eye above.
  const samples = (): number[][] => Array.from({ length: 65 }, (_, i) => curve.at(i / 64));
  let fittedTo = 0;
  const fit = fitToSphere(view, () => (fittedTo = farthest([...ctx.params.keys, ...samples()])) * FIT_MARGIN);
  let dragging = false;
  pointHandles(view, ctx, 'keys', {
    min: [-R, -R, -R],
    max: [R, R, R],
    color: color('key'),
    onPhase: (phase) => {
      dragging = phase === 'start';
      // the camera never moves under a finger; after a drag it backs off only if a point left the sphere
      if (phase === 'end' && farthest([...ctx.params.keys, ...samples()]) > fittedTo) fit.refit();
    },
  });

  let lastKeys: unknown = null;
  const update = (): void => {
    const p = ctx.params;
    if (p.keys !== lastKeys) {
      lastKeys = p.keys;
      curve = catmullRomSpline(p.keys);
      path.setCurve(curve);
      keyDots.setPoints(p.keys.flat());
      names.forEach((n, k) => plot.setFn(`${n}(u)`, coord(k)));
      if (!dragging) fit.refit(); // Reset, Undo, a permalink: fit the new points
    }
    const at = curve.at(p.u);
    mover.setPoints(at, 1);
    shadow.setPoints([at[0]!, -R, at[2]!], 1);
    drop.setPoints([...at, at[0]!, -R, at[2]!]);
    plot.cursor(p.u, `u = ${p.u.toFixed(2)}`);
    const [x, y, z] = at.map((v) => v.toFixed(2));
    live.set(String.raw`P(${p.u.toFixed(2)}) = ${bmatrix([at])}`);
    view.describe(txt.describe(p.u, x!, y!, z!));
    view.invalidate();
  };
  // 3-D: three.js code only (an SVG path has no z); the spline extrapolates its ends as three.js does
  copyAs(side, () =>
    curveItems(catmullRomSpline(ctx.params.keys), { points: ctx.params.keys, tension: 0.5 }),
  );
  ctx.onParams(update);
  update();
}
