import { catmullRomSpline, type Curve } from '../../math';
import { Dots } from '../../scene/marks/dots';
import { Polyline } from '../../scene/marks/polyline';
import { color, surface } from '../../scene/theme';
import { clockBar } from '../kit/clock-bar';
import { describeWhenStill } from '../kit/describe-still';
import { bullets, el, readout, row, split } from '../kit/layout';
import {
  RigFigure,
  avarSliders,
  avarName,
  fk,
  formatAvar,
  fromUnit,
  fromUnitInto,
  keyPicker,
  toUnit,
} from '../kit/rig';
import { AVARS } from '../kit/avars';
import { WorldLabel } from '../kit/world-label';
import { AXES } from './slide';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import './style.css';
import txt from './demo-text';

const SAMPLES = 200;
/** The unit-cube edges as one path (some edges walked twice), to frame parameter space. */
const CUBE: readonly (readonly number[])[] = [
  [-1, -1, -1],
  [1, -1, -1],
  [1, 1, -1],
  [-1, 1, -1],
  [-1, -1, -1],
  [-1, -1, 1],
  [1, -1, 1],
  [1, 1, 1],
  [-1, 1, 1],
  [-1, -1, 1],
  [-1, 1, 1],
  [-1, 1, -1],
  [1, 1, -1],
  [1, 1, 1],
  [1, -1, 1],
  [1, -1, -1],
];

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const panels = row(main);
  const rig = ctx.stage.panel(panels, {
    bounds: { x: [-1.5, 2.2], y: [-1.2, 1.6] },
    caption: txt.rigCaption,
  });
  const space = ctx.stage.panel(panels, {
    kind: '3d',
    eye: [4.6, 3.2, 5.9],
    caption: txt.spaceCaption,
  });
  const clock = ctx.stage.clock({ duration: 5, loop: true, autoplay: true, start: 0.2 });
  clockBar(main, clock);

  bullets(side, [...txt.bullets]);
  const picker = keyPicker(side, 4, (i) => {
    clock.pause();
    clock.seek(i / 3);
    ctx.set({ sel: i }, { commit: true });
  });
  const sliders = avarSliders(side, (i, v, commit) => {
    const s = ctx.params.sel;
    clock.pause();
    clock.seek(s / 3); // show the key being edited
    const keys = ctx.params.keys.map((k, j) => (j === s ? k.map((c, d) => (d === i ? v : c)) : k));
    ctx.set({ keys }, { commit });
  });
  const pickers = el('div', 'axis-pickers', side);
  el('span', '', pickers, txt.axes);
  const selects = (['ax', 'ay', 'az'] as const).map((key, n) => {
    const s = el('select', '', pickers);
    s.setAttribute('aria-label', txt.axisAria('xyz'[n]!));
    AXES.forEach((a, i) => {
      const o = el('option', '', s, AVARS[i]!.short);
      o.value = a;
    });
    s.addEventListener('change', () =>
      ctx.set({ [key]: s.value as (typeof AXES)[number] }, { commit: true }),
    );
    return s;
  });
  const poseOut = readout(side, txt.pose);
  // Two of the five avars are not on the cube's axes: say so, or editing them seems to do nothing.
  const hidden = el('p', 'keys-hidden-avars', side);
  hidden.setAttribute('aria-live', 'polite');

  // rig panel: the key being edited as a faint arm, every key's hand as a labelled dot, the hand's
  // path, the current pose on top (four faint arms at once were a tangle)
  const ghosts = [0, 1, 2, 3].map(() => new RigFigure(color('key'), { width: 4, opacity: 0.35 }));
  const tipDots = new Dots({ capacity: 4, size: 16, color: color('key') });
  const tipPath = new Polyline({ capacity: SAMPLES + 1, width: 3, color: color('catmullRom'), opacity: 0.7 });
  const figure = new RigFigure(color('object'));
  rig.add(tipPath, ...ghosts.flatMap((g) => g.objects), tipDots, ...figure.objects);
  const ghostLabels = [0, 1, 2, 3].map((i) => new WorldLabel(rig, `K${i + 1}`, color('key')));

  // parameter-space panel
  const s = surface();
  const cube = new Polyline({ capacity: CUBE.length, width: 2, color: s.faint, opacity: 0.8 });
  cube.setPoints2(CUBE);
  const path = new Polyline({ capacity: SAMPLES + 1, width: 4, color: color('catmullRom') });
  const keyDots = new Dots({ capacity: 4, size: 18, color: color('key') });
  const selRing = new Dots({ capacity: 1, size: 34, ring: 4, color: color('key') });
  const now = new Dots({ capacity: 1, size: 22, color: color('object') });
  space.add(cube, path, keyDots, selRing, now);
  // Axis names at the middle of three front edges of the cube (seen from the default eye), inside
  // the panel, and each avar's range near the edge's ends (the cube is [−1, 1]³ in unit avars).
  const EDGE: readonly (readonly number[])[] = [
    [0, -1, 1], // x along the front bottom edge
    [-1, 0, 1], // y up the front left edge
    [1, -1, 0], // z along the right bottom edge
  ];
  const axisMid = EDGE.map((e) => e.slice());
  const axisLabels = [0, 1, 2].map(() => new WorldLabel(space, '', s.axis));
  const rangeAt = (n: number, v: number): number[] => EDGE[n]!.map((c, d) => (d === n ? 0.6 * v : c));
  const rangeLabels = [0, 1, 2].map(
    () => [new WorldLabel(space, '', s.axis), new WorldLabel(space, '', s.axis)] as const,
  );
  rangeLabels.flat().forEach((l) => l.el.classList.add('keys-range-label'));
  const keyLabels = [0, 1, 2, 3].map((i) => new WorldLabel(space, `K${i + 1}`, color('key')));

  let curve: Curve = catmullRomSpline(ctx.params.keys.map(toUnit));
  const unit = new Float64Array(5);
  const buf = new Float32Array((SAMPLES + 1) * 3);
  const tipBuf = new Float32Array((SAMPLES + 1) * 3);
  const idx = (): number[] => [ctx.params.ax, ctx.params.ay, ctx.params.az].map((a) => AXES.indexOf(a));

  // The moving dot and the pose, rewritten in place every tick.
  const dot = new Float64Array(3);
  const pose = new Float64Array(AVARS.length);
  const drawNow = (): void => {
    const a = AXES.indexOf(ctx.params.ax);
    const b = AXES.indexOf(ctx.params.ay);
    const c = AXES.indexOf(ctx.params.az);
    curve.atInto(clock.t, unit);
    dot[0] = unit[a]!;
    dot[1] = unit[b]!;
    dot[2] = unit[c]!;
    now.setPoints(dot, 1);
    fromUnitInto(unit, pose);
    figure.setPose(pose);
    let text = '(';
    for (let i = 0; i < pose.length; i++) text += (i ? ', ' : '') + formatAvar(i, pose[i]!);
    poseOut.set(`${text})`);
    rig.invalidate();
    space.invalidate();
  };
  const describe = describeWhenStill(clock, space, (t) => {
    const [a, b, c] = idx();
    const at = fromUnit(curve.at(t));
    const names = [a, b, c].map((i) => avarName(i!));
    return txt.describeSpace(
      names,
      t.toFixed(2),
      [a, b, c].map((i) => formatAvar(i!, at[i!]!)),
    );
  });

  const rebuild = (): void => {
    const p = ctx.params;
    curve = catmullRomSpline(p.keys.map(toUnit));
    const [a, b, c] = idx();
    for (let i = 0; i <= SAMPLES; i++) {
      curve.atInto(i / SAMPLES, unit);
      buf[3 * i] = unit[a!]!;
      buf[3 * i + 1] = unit[b!]!;
      buf[3 * i + 2] = unit[c!]!;
      const tip = fk(fromUnit(unit))[3]!;
      tipBuf[3 * i] = tip[0];
      tipBuf[3 * i + 1] = tip[1];
    }
    path.setPoints(buf, SAMPLES + 1);
    tipPath.setPoints(tipBuf, SAMPLES + 1);
    const u = p.keys.map(toUnit);
    keyDots.setPoints(
      u.flatMap((k) => [k[a!]!, k[b!]!, k[c!]!]),
      4,
    );
    const us = u[p.sel]!;
    selRing.setPoints([us[a!]!, us[b!]!, us[c!]!], 1);
    keyLabels.forEach((l, i) => l.set([u[i]![a!]!, u[i]![b!]! + 0.12, u[i]![c!]!]));
    [a, b, c].forEach((i, n) => {
      const av = AVARS[i!]!;
      axisLabels[n]!.set(axisMid[n]!, i! < 2 ? avarName(i!) : av.short); // "root x", not a bare "x" beside the cube's own x
      rangeLabels[n]![0].set(rangeAt(n, -1), `${formatAvar(i!, av.min)}`);
      rangeLabels[n]![1].set(rangeAt(n, 1), `${formatAvar(i!, av.max)}`);
    });
    const off = [0, 1].filter((i) => ![a, b, c].includes(i)).map((i) => avarName(i));
    const hint = off.length ? txt.hiddenAvars(off) : '';
    if (hidden.textContent !== hint) hidden.textContent = hint;
    tipDots.setPoints(
      p.keys.flatMap((k) => [...fk(k)[3]!, 0]),
      4,
    );
    ghosts.forEach((g, i) => {
      g.setPose(p.keys[i]!);
      ghostLabels[i]!.set(fk(p.keys[i]!)[3]!);
      g.setVisible(i === p.sel);
    });
    selects.forEach((sel, n) => (sel.value = [p.ax, p.ay, p.az][n]!));
    picker.set(p.sel);
    sliders.set(p.keys[p.sel]!);
    sliders.setLegend(txt.avarsOfKey(p.sel + 1));
    rig.describe(txt.describeRig(p.sel + 1));
    drawNow();
    describe();
  };
  clock.onTick(drawNow);
  ctx.onParams(rebuild);
  rebuild();
}
