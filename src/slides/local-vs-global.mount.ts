import { catmullRomSpline, lagrangeCurve, movedSamples, sampleAtU, type Curve } from '../math';
import { CurveLine } from '../scene/curve-line';
import { Dots } from '../scene/dots';
import type { Panel } from '../scene/panel';
import { color, surface, type Scheme } from '../scene/theme';
import { slider } from './kit/controls';
import { bullets, el, readout, row } from './kit/layout';
import { beforeChange } from './kit/before-change';
import { pointHandles } from './kit/point-handles';
import type slide from './local-vs-global';
import type { SlideContext, SlideInstance } from './types';

/** Dense enough that the highlight dots join up even where the Lagrange curve runs fast. */
const SAMPLES = 1200;
const BOX = { x: [-2.3, 2.3], y: [-1.1, 1.8] } as const;
 // room above for the Lagrange wiggle

interface Side {
  name: string;
  panel: Panel;
  make: (p: readonly (readonly number[])[]) => Curve;
  before: CurveLine;
  now: CurveLine;
  moved: Dots;
  out: { set(v: string): void };
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const root = ctx.root;
  root.style.flexDirection = 'column';
  root.style.gap = '8px';
  root.style.paddingBottom = '56px'; // clear of the deck's toolbar
  const panels = row(root);
  const s = surface();

  // Transient drag feedback: the points at the start of the last change (not a param).
  const last = beforeChange(ctx, 'pts');

  const build = (name: string, scheme: Scheme, make: Side['make']): Side => {
    const panel = ctx.stage.panel(panels, { bounds: BOX, caption: name });
    const c = color(scheme);
    const beforeLine = new CurveLine(400, { width: 3, color: s.faint, opacity: 0.9 });
    const now = new CurveLine(400, { width: 4, color: c });
    const moved = new Dots({ capacity: SAMPLES, size: 13, color: c });
    panel.add(beforeLine, now, moved);
    const out = readout(panel.el, 'Moved:');
    return { name, panel, make, before: beforeLine, now, moved, out };
  };
  const sides = [
    build('Lagrange (global)', 'lagrange', (p) => lagrangeCurve(p)),
    build('Catmull-Rom (local)', 'catmullRom', (p) => catmullRomSpline(p)),
  ];
  pointHandles(
    sides.map((side) => side.panel),
    ctx,
    'pts',
    { min: [-2.2, -1], max: [2.2, 1.7], color: color('key'), onPhase: last.phase },
  );

  const ctl = el('div', 'lvg-controls', root);
  ctl.style.display = 'flex';
  ctl.style.gap = '40px';
  ctl.style.alignItems = 'center';
  const th = el('div', '', ctl);
  th.style.flex = '1';
  slider(th, ctx, 'threshold', { label: 'Highlight where the curve moved more than' });
  bullets(ctl, ['Faint: the curve before the drag', 'Thick: the part that moved']).style.flex = '1';

  // A drag resamples only the moving state: the state before it is sampled once per drag.
  const flat = new Float32Array(SAMPLES * 3);
  const now = new Float64Array(SAMPLES * 2);
  const mask = new Uint8Array(SAMPLES);
  const past = sides.map(() => ({ of: null as unknown, samples: new Float64Array(SAMPLES * 2) }));
  const update = (): void => {
    const p = ctx.params;
    const before = last.before;
    sides.forEach((side, si) => {
      const old = past[si]!;
      if (old.of !== before) {
        const a = side.make(before);
        side.before.setCurve(a);
        sampleAtU(a, SAMPLES, old.samples);
        old.of = before;
      }
      const b = side.make(p.pts);
      side.now.setCurve(b);
      sampleAtU(b, SAMPLES, now);
      const m = movedSamples(old.samples, now, 2, SAMPLES, p.threshold, mask);
      let k = 0;
      for (let i = 0; i < SAMPLES; i++) {
        if (!m.mask[i]) continue;
        flat[3 * k] = now[2 * i]!;
        flat[3 * k + 1] = now[2 * i + 1]!;
        flat[3 * k + 2] = 0;
        k++;
      }
      side.moved.setPoints(flat, k);
      const pct = Math.round(100 * m.fraction);
      const text =
        m.max <= p.threshold
          ? `nothing moved more than ${p.threshold.toFixed(3)}: drag a point`
          : `${pct}% of the curve (by u), at most ${m.max.toFixed(2)}`;
      side.out.set(text);
      side.panel.describe(`${side.name} through 7 points. Since the last drag ${text}.`);
      side.panel.invalidate();
    });
  };
  ctx.onParams(update);
  update();
}
