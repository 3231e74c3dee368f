import {
  catmullRomSpline,
  constantSpeed,
  moveAlong,
  parabolicEase,
  sineEase,
  type SpeedProfile,
} from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import { CHARACTER, Silhouettes } from '../../scene/marks/silhouette';
import { color } from '../../scene/theme';
import { clockBar } from '../kit/clock-bar';
import { scrubPath } from '../kit/scrub';
import { choices, slider } from '../kit/controls';
import { fmt } from '../kit/ease-views';
import { el, split } from '../kit/layout';
import { pointHandles } from '../kit/point-handles';
import { MAX_FRAMES, KEYS } from './slide';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import './style.css';
import txt from './demo-text';
import kitText from '../kit/text';

const TABLE_ROWS = 100;
type Ease = 'sine' | 'parabolic' | 'constant';
const PROFILES: Record<Ease, SpeedProfile> = {
  sine: sineEase,
  parabolic: parabolicEase(0.3, 0.7),
  constant: constantSpeed,
};
/** Where each speed curve is taught: the link of the "Speed curve" stage follows the choice. */
const SPEED_SLIDE: Record<Ease, string> = {
  sine: 'sine-ease',
  parabolic: 'parabolic-ease',
  constant: 'constant-speed',
};

/** A reference: its words around the title, the title kept in its own language (English: `lang`). */
function reference(parent: HTMLElement, r: { before: string; title: string; after: string }): void {
  const p = el('p', '', parent, r.before);
  const cite = el('span', '', p, r.title);
  cite.lang = 'en';
  p.append(r.after);
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root, 'wide');
  const stages = el('ol', 'summary-pipeline', side);
  const stage = (id: string, name: string): HTMLElement => {
    const li = el('li', '', stages);
    const a = el('a', '', li, name);
    a.href = ctx.href(id);
    return el('span', 'summary-live', li);
  };
  const live = {
    keys: stage('keyframing', txt.stages.keys),
    curve: stage('catmull-rom', txt.stages.curve),
    table: stage('arc-length-table', txt.stages.table),
    speed: stage(SPEED_SLIDE[ctx.params.ease as Ease], txt.stages.speed),
    frames: stage('speed-pipeline', txt.stages.frames),
  };
  const speedLink = stages.children[3]!.querySelector('a')!;
  choices(side, ctx, 'ease', txt.speedCurve, txt.eases);
  slider(side, ctx, 'frames', { label: txt.frames });
  const refs = el('div', 'summary-refs', side);
  el('p', '', refs, txt.references);
  reference(refs, txt.parent);
  reference(refs, txt.igarashi);

  const panel = ctx.stage.panel(main, {
    bounds: { x: [-2, 2], y: [-1, 1] },
    caption: txt.caption,
  });
  const clock = ctx.stage.clock({ duration: 3, loop: true, autoplay: true, start: 0.3 });
  clockBar(main, clock);
  const path = new CurveLine(300, { width: 4, color: color('catmullRom'), opacity: 0.7 });
  const frames = new Dots({ capacity: MAX_FRAMES + 1, size: 13, color: color('sine') });
  const mover = new Silhouettes(CHARACTER, 1, color('object'));
  panel.add(path, frames, mover);
  const buf = new Float32Array((MAX_FRAMES + 1) * 3);

  let curve = catmullRomSpline(ctx.params.keys);
  let motion = moveAlong(curve, sineEase);
  const draw = (t: number): void => {
    const u = motion.uAt(t);
    mover.setOnCurve(curve, u, 0.22);
    panel.invalidate();
  };
  const object = scrubPath(panel, clock, { at: (t, out) => void motion.atInto(t, out) });
  pointHandles(panel, ctx, 'keys', {
    label: (i) => kitText.key(i + 1),
    min: [-1.9, -0.95],
    max: [1.9, 0.95],
    color: color('key'),
  });
  const update = (): void => {
    const p = ctx.params;
    const ease = p.ease as Ease;
    curve = catmullRomSpline(p.keys);
    motion = moveAlong(curve, PROFILES[ease], { samples: TABLE_ROWS });
    path.setCurve(curve);
    const n = p.frames;
    for (let k = 0; k <= n; k++) motion.atInto(k / n, buf, 3 * k);
    for (let k = 0; k <= n; k++) buf[3 * k + 2] = 0;
    frames.setColor(color(ease));
    frames.setPoints(buf, n + 1);
    speedLink.href = ctx.href(SPEED_SLIDE[ease]);
    live.keys.textContent = txt.keysValue(KEYS);
    live.curve.textContent = txt.curveValue(fmt(motion.length));
    live.table.textContent = txt.tableValue(TABLE_ROWS);
    live.speed.textContent = txt.speedValue(txt.eases[ease], fmt(PROFILES[ease].peakVelocity));
    // n equal steps of t give n + 1 dots, the first and last keys' frames included.
    live.frames.textContent = txt.framesValue(n);
    panel.describe(txt.describe(fmt(motion.length), KEYS, txt.eases[ease], n, ease === 'constant'));
    draw(clock.t);
    object.place();
  };
  clock.onTick(draw);
  ctx.onParams(update);
  update();
}
