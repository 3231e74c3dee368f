import { catmullRomSpline, heading, keyframeSchedule } from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import { CHARACTER, Silhouettes } from '../../scene/marks/silhouette';
import { color } from '../../scene/theme';
import { clockBar } from '../kit/clock-bar';
import { el, para } from '../kit/layout';
import { pointHandles } from '../kit/point-handles';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import './style.css';
import txt from './demo-text';

/** Four in-betweens in each of the four gaps between five keys: 16 in all, evenly counted frames. */
const PER_GAP = 4;
const FRAMES = keyframeSchedule(5, PER_GAP);
const INBETWEENS = FRAMES.filter((f) => !f.key);

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const root = ctx.root;
  root.classList.add('title-layout');
  const text = el('div', 'title-text', root);
  el('p', 'title-kicker', text, txt.kicker);
  el('h1', 'title-main', text, txt.heading);
  para(text, txt.author, 'title-author');
  const source = para(text, txt.source.before, 'title-source');
  el('span', '', source, txt.source.title).lang = 'en';
  source.append(txt.source.after);
  // How to go on depends on where the slide is read: the keys in the deck, the Next button of the
  // reflowed deck, scrolling in the study view (title.css shows the one that applies); an embed
  // holds this slide alone.
  const hint = para(text, txt.hintDrag, 'title-hint');
  el('span', 'title-hint-keys', hint, ctx.embed ? txt.hintKeysEmbed : txt.hintKeys);
  if (!ctx.embed) {
    el('span', 'title-hint-reflow', hint, txt.hintReflow);
    el('span', 'title-hint-study', hint, txt.hintStudy);
  }
  const demo = el('div', 'title-demo', root);
  const panel = ctx.stage.panel(demo, {
    bounds: { x: [-2, 2], y: [-1.1, 1.1] },
    caption: txt.caption(
      FRAMES.filter((f) => f.key).map((f) => f.frame),
      INBETWEENS.length,
      PER_GAP,
    ),
  });
  const clock = ctx.stage.clock({ duration: 4, autoplay: true, loop: true, start: 0.62 });
  clockBar(demo, clock);

  const path = new CurveLine(300, { width: 4, color: color('catmullRom'), opacity: 0.55 });
  const onion = new Silhouettes(CHARACTER, INBETWEENS.length, color('catmullRom'), 0.22);
  const keys = new Silhouettes(CHARACTER, 5, color('key'), 0.9);
  const mover = new Silhouettes(CHARACTER, 1, color('object'));
  const keyDots = new Dots({ capacity: 5, size: 10, color: color('key') });
  panel.add(path, onion, keys, mover, keyDots);

  let curve = catmullRomSpline(ctx.params.keys);
  const poseAt = (u: number): { x: number; y: number; angle: number; scale: number } => {
    const p = curve.at(u);
    const angle = heading(curve, u);
    return { x: p[0]!, y: p[1]!, angle, scale: 0.24 };
  };
  const drawMover = (): void => {
    mover.setOnCurve(curve, clock.t, 0.24); // one frame is one equal step of time: u runs with the clock
    panel.invalidate();
  };
  const rebuild = (): void => {
    const pts = ctx.params.keys;
    curve = catmullRomSpline(pts);
    path.setCurve(curve);
    onion.setPoses(INBETWEENS.map((f) => poseAt(f.u)));
    keys.setPoses(pts.map((_, i) => poseAt(i / (pts.length - 1))));
    keyDots.setPoints2(pts);
    panel.describe(txt.describe(INBETWEENS.length));
    drawMover();
  };
  pointHandles(panel, ctx, 'keys', {
    label: (i) => txt.key(i + 1),
    min: [-2, -1.05],
    max: [2, 1.05],
    color: color('key'),
    tag: false,
  });
  clock.onTick(drawMover);
  ctx.onParams(rebuild);
  rebuild();
}
