import { catmullRomSpline, heading } from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { CHARACTER, Silhouettes, type Pose2 } from '../../scene/marks/silhouette';
import { color, surface } from '../../scene/theme';
import { clockBar } from '../kit/clock-bar';
import { slider, toggle } from '../kit/controls';
import { bullets, el, readout, split } from '../kit/layout';
import { pointHandles } from '../kit/point-handles';
import { KEYS } from './slide';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import './style.css';
import txt from './demo-text';

/** Frame f of F, and whether it is a key: keys sit every (n + 1) frames. */
function frameInfo(t: number, inbetweens: number): { frame: number; frames: number; key: number | null } {
  const per = inbetweens + 1;
  const frames = (KEYS - 1) * per;
  const frame = Math.min(frames, Math.max(0, Math.round(t * frames)));
  return { frame, frames, key: frame % per === 0 ? frame / per + 1 : null };
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  bullets(side, [...txt.bullets]);
  slider(side, ctx, 'inbetweens', { label: txt.inbetweens });
  toggle(side, ctx, 'onion', txt.onion);
  const frameOut = readout(side, txt.frame);

  const panel = ctx.stage.panel(main, {
    bounds: { x: [-2, 2], y: [-1.1, 1.1] },
    caption: txt.caption,
  });
  const clock = ctx.stage.clock({ duration: 4, loop: true, autoplay: true, start: 0.3 });
  const timeline = el('div', 'timeline', main);
  timeline.setAttribute('data-prevent-swipe', '');
  const track = el('div', 'timeline-track', timeline);
  const playhead = el('div', 'timeline-playhead', track);
  playhead.setAttribute('aria-hidden', 'true');
  clockBar(main, clock, txt.clock);

  const path = new CurveLine(240, { width: 3, color: surface().faint, opacity: 0.6 });
  const onion = new Silhouettes(CHARACTER, (KEYS - 1) * 13 + 1, color('catmullRom'), 0.28);
  const keys = new Silhouettes(CHARACTER, KEYS, color('key'), 0.85);
  const mover = new Silhouettes(CHARACTER, 1, color('object'));
  panel.add(path, onion, keys, mover);

  let curve = catmullRomSpline(ctx.params.keys);
  const pose = (u: number): Pose2 => {
    const p = curve.at(u);
    return { x: p[0]!, y: p[1]!, angle: heading(curve, u), scale: 0.26 };
  };

  const buildTrack = (): void => {
    const { frames } = frameInfo(0, ctx.params.inbetweens);
    track.querySelectorAll('.timeline-mark').forEach((m) => m.remove());
    for (let f = 0; f <= frames; f++) {
      const info = frameInfo(f / frames, ctx.params.inbetweens);
      const isKey = info.key !== null;
      const mark = el(isKey ? 'button' : 'span', `timeline-mark ${isKey ? 'is-key' : 'is-inbetween'}`, track);
      mark.style.left = `${(100 * f) / frames}%`;
      if (mark instanceof HTMLButtonElement) {
        mark.type = 'button';
        mark.setAttribute('aria-label', txt.goToKey(info.key!));
        mark.addEventListener('click', () => {
          clock.pause();
          clock.seek(f / frames);
        });
      }
    }
  };

  // The mover's pose and the frame on show, rewritten in place: the playhead and the readout
  // change only when the frame does, not on every tick.
  let shownFrame = -1;
  let shownFrames = -1;
  const drawFrame = (): void => {
    const info = frameInfo(clock.t, ctx.params.inbetweens);
    const u = info.frame / info.frames;
    mover.setOnCurve(curve, u, 0.26);
    panel.invalidate();
    if (info.frame === shownFrame && info.frames === shownFrames) return;
    shownFrame = info.frame;
    shownFrames = info.frames;
    playhead.style.left = `${(100 * info.frame) / info.frames}%`;
    frameOut.set(
      info.key !== null
        ? txt.frameKey(info.frame, info.frames, info.key)
        : txt.frameInbetween(info.frame, info.frames),
    );
  };

  const rebuild = (): void => {
    const p = ctx.params;
    curve = catmullRomSpline(p.keys);
    path.setCurve(curve);
    const { frames } = frameInfo(0, p.inbetweens);
    const poses: Pose2[] = [];
    if (p.onion)
      for (let f = 0; f <= frames; f++) if (f % (p.inbetweens + 1) !== 0) poses.push(pose(f / frames));
    onion.setPoses(poses);
    keys.setPoses(p.keys.map((_, i) => pose(i / (KEYS - 1))));
    buildTrack();
    panel.describe(txt.describe(KEYS, p.inbetweens, p.onion));
    drawFrame();
  };

  pointHandles(panel, ctx, 'keys', {
    label: (i) => txt.key(i + 1),
    min: [-1.9, -1],
    max: [1.9, 1],
    color: color('key'),
  });
  clock.onTick(drawFrame);
  ctx.onParams(rebuild);
  rebuild();
}
