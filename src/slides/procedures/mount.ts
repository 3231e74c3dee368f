import {
  bezierSpline,
  catmullRomSpline,
  constantSpeed,
  hermiteSpline,
  linearSpline,
  moveAlong,
  sineEase,
  type Curve,
  type Motion,
} from '../../math';
import { Dots } from '../../scene/marks/dots';
import { Polyline } from '../../scene/marks/polyline';
import { color } from '../../scene/theme';
import { clockBar } from '../kit/clock-bar';
import { choices, slider } from '../kit/controls';
import { para, split } from '../kit/layout';
import { RigFigure, avarSliders, fk, fromUnit, fromUnitInto, keyPicker, toUnit } from '../kit/rig';
import { WorldLabel } from '../kit/world-label';
import { MAX_INB, INTERPS } from './slide';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import txt from './demo-text';

type Interp = (typeof INTERPS)[number];
const MAX_FRAMES = 3 * (MAX_INB + 1) + 1;
const PATH_SAMPLES = 240;
/** The curve through the keys (in unit avar space) for each choice of step 2. */
export function interpolate(kind: Interp, keys: readonly (readonly number[])[]): Curve {
  switch (kind) {
    case 'linear':
      return linearSpline(keys);
    case 'catmullRom':
      return catmullRomSpline(keys);
    case 'hermite': // flat tangents: the animator's "stop at every key"
      return hermiteSpline(
        keys,
        keys.map((k) => k.map(() => 0)),
      );
    case 'bezier': // one cubic Bézier segment: K2 and K3 pull the curve, it passes through K1 and K4
      return bezierSpline(keys);
  }
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root, 'wide');
  const panel = ctx.stage.panel(main, {
    bounds: { x: [-2.1, 2.7], y: [-0.8, 1.5] },
    caption: txt.caption,
  });
  const clock = ctx.stage.clock({ duration: 4, loop: true, autoplay: true, start: 0.5 });
  clockBar(main, clock);

  const picker = keyPicker(side, 4, (i) => ctx.set({ sel: i }, { commit: true }), undefined, txt.pickKey);
  const sliders = avarSliders(side, (i, v, commit) => {
    const s = ctx.params.sel;
    const keys = ctx.params.keys.map((k, j) => (j === s ? k.map((c, d) => (d === i ? v : c)) : k));
    ctx.set({ keys }, { commit });
  });
  choices(side, ctx, 'interp', txt.interp, txt.interpLabels);
  // What the chosen interpolation does, on screen (Bézier does not interpolate: it says so here).
  const note = para(side, '', 'procedures-note');
  note.setAttribute('aria-live', 'polite');
  choices(side, ctx, 'speed', txt.speed, txt.speedLabels);
  slider(side, ctx, 'inbetweens', { label: txt.inbetweens });

  const onion = Array.from(
    { length: MAX_FRAMES },
    () => new RigFigure(color('catmullRom'), { width: 3, opacity: 0.22 }),
  );
  // Keys solid and dark whatever the interpolation's colour (linear's is a grey too); in-betweens faint.
  const keyFigs = [0, 1, 2, 3].map(() => new RigFigure(color('key'), { width: 6, opacity: 1 }));
  const path = new Polyline({ capacity: PATH_SAMPLES + 1, width: 4, color: color('catmullRom') });
  const frameDots = new Dots({ capacity: MAX_FRAMES, size: 12, color: color('catmullRom') });
  const mover = new RigFigure(color('object'));
  panel.add(
    ...onion.flatMap((f) => f.objects),
    ...keyFigs.flatMap((f) => f.objects),
    path,
    frameDots,
    ...mover.objects,
  );
  const labels = [0, 1, 2, 3].map((i) => new WorldLabel(panel, `K${i + 1}`, color('key')));

  let motion: Motion = moveAlong(catmullRomSpline(ctx.params.keys.map(toUnit)), constantSpeed);
  const unit = new Float64Array(5);
  const pathBuf = new Float32Array((PATH_SAMPLES + 1) * 3);
  const dotBuf = new Float32Array(MAX_FRAMES * 3);

  const moverPose = new Float64Array(5);
  const drawNow = (): void => {
    motion.atInto(clock.t, unit);
    mover.setPose(fromUnitInto(unit, moverPose));
    panel.invalidate();
  };

  const rebuild = (): void => {
    const p = ctx.params;
    const curve = interpolate(p.interp, p.keys.map(toUnit));
    motion = moveAlong(curve, p.speed === 'ease' ? sineEase : constantSpeed, { samples: 200 });
    const c = color(p.interp);
    path.setColor(c);
    const faint = p.interp === 'linear' ? 0.5 : 1; // linear's grey would read as a key at full strength
    path.setOpacity(faint);
    frameDots.setColor(c);
    frameDots.setOpacity(faint);
    for (let i = 0; i <= PATH_SAMPLES; i++) {
      curve.atInto(i / PATH_SAMPLES, unit);
      const tip = fk(fromUnit(unit))[3]!;
      pathBuf[3 * i] = tip[0];
      pathBuf[3 * i + 1] = tip[1];
    }
    path.setPoints(pathBuf, PATH_SAMPLES + 1);
    const frames = 3 * (p.inbetweens + 1);
    onion.forEach((f, i) => {
      f.setVisible(i <= frames);
      if (i > frames) return;
      f.setColor(c);
      motion.atInto(i / frames, unit);
      const pose = fromUnit(unit);
      f.setPose(pose);
      const tip = fk(pose)[3]!;
      dotBuf[3 * i] = tip[0];
      dotBuf[3 * i + 1] = tip[1];
    });
    frameDots.setPoints(dotBuf, frames + 1);
    keyFigs.forEach((f, i) => {
      f.setPose(p.keys[i]!);
      f.bones.setOpacity(i === p.sel ? 1 : 0.8);
      labels[i]!.set(fk(p.keys[i]!)[3]!);
    });
    picker.set(p.sel);
    sliders.set(p.keys[p.sel]!);
    sliders.setLegend(txt.keyLegend(p.sel + 1));
    const names: Record<Interp, string> = txt.names;
    const notes: Record<Interp, string> = txt.notes;
    if (note.textContent !== notes[p.interp]) note.textContent = notes[p.interp];
    panel.describe(txt.describe(p.sel + 1, names[p.interp], p.speed === 'ease', frames + 1));
    drawNow();
  };
  clock.onTick(drawNow);
  ctx.onParams(rebuild);
  rebuild();
}
