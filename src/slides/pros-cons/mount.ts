import { Formula } from '../../scene/formula/formula';
import { CHARACTER, Silhouettes, type Pose2 } from '../../scene/marks/silhouette';
import { color } from '../../scene/theme';
import { clockBar } from '../kit/clock-bar';
import { choices, slider } from '../kit/controls';
import { bullets, el, para, split } from '../kit/layout';
import { MAX_OBJECTS } from './slide';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import './style.css';
import txt from './demo-text';
import { num } from '../../i18n';

/** A key every 4 frames at 24 frames per second: a common density for hand-keyed motion. */
const KEYS_PER_SECOND = 6;
/** Avars per object: a grass blade bends at its base, middle and tip; a walking person about 30. */
const AVARS_PER_OBJECT = { grass: 3, crowd: 30 } as const;
/** Keys an animator would set: objects × avars × keys per avar. */
function keyCount(objects: number, avars: number, seconds: number): number {
  return (
    Math.max(0, Math.round(objects)) *
    Math.max(0, Math.round(avars)) *
    Math.max(0, Math.round(seconds * KEYS_PER_SECOND))
  );
}
/** A thin blade pointing along +x from its base at the origin (Silhouettes turn it upright). */
const BLADE: readonly (readonly [number, number])[] = [
  [0, -0.014],
  [0.6, -0.009],
  [1, 0],
  [0.6, 0.009],
  [0, 0.014],
];
/** A fixed pseudo-random number in [0, 1) per index, so the field looks the same on every load. */
const hash = (i: number, k: number): number => {
  const x = Math.sin(i * 127.1 + k * 311.7) * 43758.5453;
  return x - Math.floor(x);
};

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  bullets(side, [...txt.bullets]);
  const panel = ctx.stage.panel(main, {
    bounds: { x: [-2, 2], y: [-0.1, 2.8] },
    caption: txt.caption,
  });
  const clock = ctx.stage.clock({ duration: 4, loop: true, autoplay: true, hold: 0 });
  clockBar(main, clock);
  choices(side, ctx, 'scene', txt.scene, txt.sceneLabels);
  slider(side, ctx, 'objects', { label: txt.objects });
  slider(side, ctx, 'seconds', { label: txt.shotLength, format: (v) => txt.seconds(v) });
  const formula = new Formula(side, '');
  const big = el('div', 'big-count', side);
  big.setAttribute('aria-live', 'polite');
  para(side, txt.keysByHand, 'big-count-caption');

  const grass = new Silhouettes(BLADE, MAX_OBJECTS, color('catmullRom'), 0.9);
  const crowd = new Silhouettes(CHARACTER, MAX_OBJECTS, color('object'), 0.9);
  panel.add(grass, crowd);
  const poses: Pose2[] = Array.from({ length: MAX_OBJECTS }, () => ({ x: 0, y: 0, angle: 0, scale: 1 }));

  const draw = (): void => {
    const { scene, objects } = ctx.params;
    const n = objects;
    const tau = 2 * Math.PI * clock.t; // whole periods per loop, so the loop is seamless
    for (let i = 0; i < n; i++) {
      const p = poses[i]!;
      const x0 = -1.95 + 3.9 * hash(i, 1);
      if (scene === 'grass') {
        // a gust travels across the field from left to right
        p.x = x0;
        p.y = 0.02 * hash(i, 2);
        p.angle = Math.PI / 2 - 0.12 - 0.22 * Math.sin(tau - 2.2 * x0 + hash(i, 3));
        p.scale = 0.9 + 0.9 * hash(i, 4);
      } else {
        const y0 = 0.15 + 2.5 * hash(i, 2);
        const dir = hash(i, 3) < 0.5 ? 1 : -1;
        const r = 0.08 + 0.1 * hash(i, 4);
        const a = dir * tau + 6.28 * hash(i, 5);
        p.x = x0 + r * Math.cos(a);
        p.y = y0 + r * Math.sin(a) * 0.6;
        p.angle = a + dir * (Math.PI / 2);
        p.scale = 0.1;
      }
    }
    (scene === 'grass' ? grass : crowd).setPoses(poses, undefined, n);
    panel.invalidate();
  };

  const rebuild = (): void => {
    const { scene, objects, seconds } = ctx.params;
    const avars = AVARS_PER_OBJECT[scene];
    const perAvar = seconds * KEYS_PER_SECOND;
    const total = keyCount(objects, avars, seconds);
    grass.visible = scene === 'grass';
    crowd.visible = scene === 'crowd';
    const thing = scene === 'grass' ? txt.tex.blades : txt.tex.people;
    formula.set(
      `\\underbrace{\\live{${objects}}}_{\\text{${thing}}} \\times \\underbrace{${avars}}_{\\text{${txt.tex.avars}}} \\times \\underbrace{\\live{${perAvar}}}_{\\text{${txt.tex.keysPerAvar}}}`,
    );
    big.textContent = num(total, 0, { group: true });
    panel.describe(
      txt.describe(scene === 'grass', objects, avars, seconds, perAvar, num(total, 0, { group: true })),
    );
    draw();
  };
  clock.onTick(draw);
  ctx.onParams(rebuild);
  rebuild();
}
