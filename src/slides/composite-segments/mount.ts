import {
  catmullRomSpline,
  continuityAt,
  linearSpline,
  naturalSpline,
  segmentsMoved,
  type PiecewiseCubic,
} from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import type { Panel } from '../../scene/panel/panel';
import { color, surface, type Scheme } from '../../scene/theme';
import { beforeChange } from '../kit/before-change';
import { equalUTicks } from '../kit/equal-u';
import { choices } from '../kit/controls';
import { bullets, el, readout, split } from '../kit/layout';
import { pointHandles } from '../kit/point-handles';
import { N, SCHEMES } from './slide';
import { copyAs, curveItems } from '../kit/copy-as';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import '../kit/world-label.css'; // builds .world-label labels itself

const SEGS = N - 1;
import txt from './demo-text';
type SchemeId = (typeof SCHEMES)[number];
const BUILD: Record<SchemeId, (p: readonly (readonly number[])[]) => PiecewiseCubic> = {
  linear: linearSpline,
  catmullRom: (p) => catmullRomSpline(p),
  natural: naturalSpline,
};
const NAMES: Record<SchemeId, string> = txt.names;
/** What a joint keeps, in the lecture's words. */
const KEEPS = txt.keeps;
/** The name of the continuity order k (−1..2) for a joint's tag. */
function orderName(k: -1 | 0 | 1 | 2): string {
  return k < 0 ? txt.none : `C${k}`;
}
/** A label at a world point of a 2-D panel, moved with set(). */
function label(
  panel: Panel,
  className = '',
): { el: HTMLElement; set(at: readonly number[], text: string): void } {
  const e = el('span', `world-label${className ? ' ' + className : ''}`, panel.overlay);
  e.setAttribute('aria-hidden', 'true');
  let at: readonly number[] = [0, 0];
  const place = (): void => {
    const [fx, fy] = panel.toBox(at);
    e.style.left = `${(fx * 100).toFixed(2)}%`;
    e.style.top = `${(fy * 100).toFixed(2)}%`;
  };
  panel.onLayout(place);
  return {
    el: e,
    set(p, text) {
      at = p;
      if (e.textContent !== text) e.textContent = text;
      place();
    },
  };
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  bullets(side, [...txt.bullets]);
  choices(side, ctx, 'scheme', txt.joinedBy, NAMES);
  const keeps = readout(side, txt.everyJointKeeps);
  const movedOut = readout(side, txt.lastDragMoved);
  const local = el('p', 'composite-local', side);
  const panel = ctx.stage.panel(main, { bounds: { x: [-2.3, 2.3], y: [-1.1, 1.2] }, caption: txt.caption });

  // The curve before the last drag, faint: which segments moved is then visible, not only counted.
  const last = beforeChange(ctx, 'pts');
  const ghost = new CurveLine(300, { width: 3, color: surface().faint, opacity: 0.9 });
  const lines = Array.from({ length: SEGS }, () => new CurveLine(100, { width: 6 }));
  panel.add(ghost, ...lines);
  const segLabels = lines.map(() => label(panel));
  const jointLabels = Array.from({ length: SEGS - 1 }, () => label(panel));
  pointHandles(panel, ctx, 'pts', {
    min: [-2.2, -1],
    max: [2.2, 1.1],
    color: color('key'),
    tag: false,
    onPhase: last.phase,
  });
  // each segment runs over an equal share of u: the ticks show how fast each one is traversed
  const ticks = equalUTicks(panel, ctx, 'ticks', { parent: side, maxSegments: SEGS });

  // In a phone's column a world unit is a few dozen pixels: "segment 3" would lie over its joint's
  // tag and its neighbour's name. There the number alone names a segment (the caption counts them).
  const narrow = (): boolean => panel.view.clientWidth < 700; // layout px: a phone's column is about 560, the projector's panel 1060
  const update = (): void => {
    const p = ctx.params;
    const scheme = p.scheme as Scheme & SchemeId;
    const curve = BUILD[p.scheme](p.pts);
    const c = color(scheme);
    lines.forEach((line, i) => {
      line.setColor(c);
      // Two tones per scheme: even segments full, odd ones lighter and wider, so each reads as one piece.
      line.setOpacity(i % 2 === 0 ? 1 : 0.45);
      line.setWidth(i % 2 === 0 ? 5 : 9);
      line.setCurveRange(curve, i / SEGS, (i + 1) / SEGS);
      // Segment name beside its middle, pushed off the curve along the normal.
      const u = (i + 0.5) / SEGS;
      const at = curve.at(u);
      const d = curve.derivative(u);
      const len = Math.hypot(d[0]!, d[1]!) || 1;
      const off = i % 2 === 0 ? 0.4 : -0.3; // alternate sides, so neighbouring names never touch
      // kept inside the panel (a label is about 0.8 wide in world units), so "segment 5" is never cut off
      const lx = Math.max(-1.85, Math.min(1.85, at[0]! + (d[1]! / len) * off));
      const ly = Math.max(-0.95, Math.min(1.1, at[1]! - (d[0]! / len) * off));
      segLabels[i]!.set([lx, ly], narrow() ? `${i + 1}` : txt.segment(i + 1));
      segLabels[i]!.el.style.color = c;
    });
    const orders = jointLabels.map((lab, j) => {
      const u = (j + 1) / SEGS;
      const k = continuityAt(curve, u).k;
      const at = curve.at(u);
      lab.set([at[0]!, at[1]! + 0.12], orderName(k));
      return k;
    });
    ticks.set(curve);
    const before = BUILD[p.scheme](last.before);
    ghost.setCurve(last.before === p.pts ? null : before);
    const moved = segmentsMoved(before, curve).flatMap((m, i) => (m > 1e-9 ? [i + 1] : []));
    movedOut.set(moved.length ? txt.moved(moved, SEGS) : txt.nothingYet);
    const localText = p.scheme === 'natural' ? txt.global : txt.local(p.scheme === 'linear' ? 2 : 4);
    if (local.textContent !== localText) local.textContent = localText;
    const least = Math.min(...orders) as -1 | 0 | 1 | 2;
    keeps.set(KEEPS[least + 1]!);
    panel.setCaption(
      txt.captionOf(
        NAMES[p.scheme],
        SEGS,
        orders.map((k) => orderName(k as -1 | 0 | 1 | 2)),
      ),
    );
    panel.describe(
      txt.describe(
        NAMES[p.scheme],
        SEGS,
        N,
        orders.map((k) => orderName(k as -1 | 0 | 1 | 2)),
      ),
    );
    panel.invalidate();
  };
  copyAs(side, () => {
    const { scheme, pts } = ctx.params;
    // Catmull-Rom here extrapolates its ends as three.js does: its CatmullRomCurve3 is the same curve
    return curveItems(
      BUILD[scheme](pts),
      scheme === 'catmullRom' ? { points: pts, tension: 0.5 } : undefined,
    );
  });
  ctx.onParams(update);
  // A layout switch or a turn of the device changes the panel's width, and with it the names.
  let wasNarrow = narrow();
  panel.onLayout(() => {
    if (narrow() !== wasNarrow) {
      wasNarrow = narrow();
      update();
    }
  });
  update();
}
