import { catmullRomSpline, heading, moveAlong, sineEase } from '../math';
import { CurveLine } from '../scene/curve-line';
import { Dots } from '../scene/dots';
import { CHARACTER, Silhouettes } from '../scene/silhouette';
import { color } from '../scene/theme';
import { clockBar } from './kit/clock-bar';
import { el, para } from './kit/layout';
import { pointHandles } from './kit/point-handles';
import type slide from './title';
import type { SlideContext, SlideInstance } from './types';
import './title.css';

const INBETWEENS = 16;

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const root = ctx.root;
  root.classList.add('title-layout');
  const text = el('div', 'title-text', root);
  el('p', 'title-kicker', text, 'Computer Animation');
  el('h1', 'title-main', text, 'Keyframing by Interpolation');
  para(text, 'Wen-Chieh (Steve) Lin, National Chiao-Tung University', 'title-author');
  para(text, 'after Parent, Computer Animation, chapter 3 and appendix B', 'title-source');
  para(text, 'Drag a key. Press K to play or pause, → for the next slide.', 'title-hint');
  const demo = el('div', 'title-demo', root);
  const panel = ctx.stage.panel(demo, {
    bounds: { x: [-2, 2], y: [-1.1, 1.1] },
    caption: 'Five keys, sixteen in-betweens',
  });
  const clock = ctx.stage.clock({ duration: 4, autoplay: true, loop: true, start: 0.62 });
  clockBar(demo, clock);

  const path = new CurveLine(300, { width: 4, color: color('catmullRom'), opacity: 0.55 });
  const onion = new Silhouettes(CHARACTER, INBETWEENS + 1, color('catmullRom'), 0.22);
  const keys = new Silhouettes(CHARACTER, 5, color('key'), 0.9);
  const mover = new Silhouettes(CHARACTER, 1, color('object'));
  const keyDots = new Dots({ capacity: 5, size: 10, color: color('key') });
  panel.add(path, onion, keys, mover, keyDots);

  let motion = moveAlong(catmullRomSpline(ctx.params.keys), sineEase, { samples: 200 });
  let curve = catmullRomSpline(ctx.params.keys);
  const poseAt = (u: number): { x: number; y: number; angle: number; scale: number } => {
    const p = curve.at(u);
    const angle = heading(curve, u);
    return { x: p[0]!, y: p[1]!, angle, scale: 0.24 };
  };
  const drawMover = (): void => {
    mover.setOnCurve(curve, motion.uAt(clock.t), 0.24);
    panel.invalidate();
  };
  const rebuild = (): void => {
    const pts = ctx.params.keys;
    curve = catmullRomSpline(pts);
    motion = moveAlong(curve, sineEase, { samples: 200 });
    path.setCurve(curve);
    onion.setPoses(Array.from({ length: INBETWEENS + 1 }, (_, i) => poseAt(motion.uAt(i / INBETWEENS))));
    keys.setPoses(pts.map((_, i) => poseAt(i / (pts.length - 1))));
    keyDots.setPoints2(pts);
    panel.describe(
      `A character moves along a smooth path through five keys, with ${INBETWEENS} in-betweens spaced closer near the ends, where it eases in and out.`,
    );
    drawMover();
  };
  pointHandles(panel, ctx, 'keys', {
    label: (i) => `key ${i + 1}`,
    min: [-2, -1.05],
    max: [2, 1.05],
    color: color('key'),
    tag: false,
  });
  clock.onTick(drawMover);
  ctx.onParams(rebuild);
  rebuild();
}
