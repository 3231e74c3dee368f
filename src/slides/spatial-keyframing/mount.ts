import { gridRange, linearSpline, rayAtZ, spatialKeyframes, type Curve } from '../../math';
import { Dots } from '../../scene/marks/dots';
import { Handle } from '../../scene/marks/handle';
import { Polyline } from '../../scene/marks/polyline';
import { color, surface } from '../../scene/theme';
import { clockBar } from '../kit/clock-bar';
import { button } from '../kit/controls';
import { bullets, el, para, readout, row, split } from '../kit/layout';
import { RigFigure, formatAvar } from '../kit/rig';
import { WorldLabel } from '../kit/world-label';
import { MAX_PATH } from './slide';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import txt from './demo-text';

/** Marker positions in 3-D: a tetrahedron, so every direction of the cursor changes the blend. */
const MARKERS: readonly (readonly number[])[] = [
  [-1, -0.6, -0.6],
  [1, -0.6, -0.6],
  [0, -0.6, 1],
  [0, 0.9, 0],
];
/** One key pose (root x, root y, θ1, θ2, θ3) per marker. */
const POSES: readonly (readonly number[])[] = [
  [0, -0.5, 10, 5, 0],
  [0, -0.5, 60, 80, 60],
  [0, -0.5, -70, -20, -20],
  [0, -0.5, 130, -140, -110],
];
/** Where the key-pose thumbnails' roots sit in the pose panel (corners, clear of the blended arm). */
const THUMBS: readonly [number, number][] = [
  [-1.75, 1.25],
  [0.75, 1.25],
  [-1.6, -0.85], // C droops downwards: its root higher up
  [0.75, -1.75],
];
const CURSOR_BOX = { min: [-1.2, -0.6, -1.2], max: [1.2, 1.2, 1.2] } as const;
const ANGLES = ['θ1', 'θ2', 'θ3'];

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const panels = row(main);
  const space = ctx.stage.panel(panels, {
    kind: '3d',
    eye: [3.4, 2.9, 5.6],
    target: [0, -0.1, 0],
    caption: txt.spaceCaption,
  });
  const posePanel = ctx.stage.panel(panels, {
    bounds: { x: [-1.9, 1.9], y: [-2.1, 2.1] },
    caption: txt.poseCaption,
  });
  const clock = ctx.stage.clock({ duration: 6, loop: false, autoplay: false });
  clockBar(main, clock, txt.clock);
  bullets(side, txt.bullets);
  const buttons = el('div', 'button-row', side);
  const rec = button(buttons, txt.record, () => toggleRecord());
  rec.setAttribute('aria-pressed', 'false');
  const play = button(buttons, txt.playBack, () => {
    if (ctx.params.path.length < 2) return;
    stopRecord();
    clock.seek(0);
    clock.play();
  });
  button(buttons, txt.clear, () => ctx.set({ path: [] }, { commit: true }));
  const depthWrap = el('div', 'control control-slider', side);
  const depthLab = el('label', '', depthWrap, txt.depth);
  const depth = el('input', '', depthWrap);
  depth.type = 'range';
  depth.id = depthLab.htmlFor = `sk-depth-${Math.random().toString(36).slice(2, 7)}`;
  depth.min = '-1.2';
  depth.max = '1.2';
  depth.step = '0.02';
  const setDepth = (commit: boolean): void => {
    const c = ctx.params.cursor[0]!;
    ctx.set({ cursor: [[c[0]!, c[1]!, depth.valueAsNumber]] }, { commit });
  };
  depth.addEventListener('input', () => setDepth(false));
  depth.addEventListener('change', () => setDepth(true));
  const recOut = readout(side, txt.recorded);
  const poseOut = readout(side, txt.pose);
  const beyond = el('p', 'spatial-beyond', side);
  beyond.setAttribute('aria-live', 'polite');

  const blend = spatialKeyframes(MARKERS, POSES);
  // The keys' range of each joint angle, and how far the blend goes over the cursor's box (grid scan, math).
  const keyLo = [2, 3, 4].map((i) => Math.min(...POSES.map((q) => q[i]!)));
  const keyHi = [2, 3, 4].map((i) => Math.max(...POSES.map((q) => q[i]!)));
  // between the markers: their bounding box (further out the blend extrapolates, and the rig clamps)
  const spanLo = [0, 1, 2].map((d) => Math.min(...MARKERS.map((m) => m[d]!)));
  const spanHi = [0, 1, 2].map((d) => Math.max(...MARKERS.map((m) => m[d]!)));
  const over = gridRange((x) => blend(x).slice(2), spanLo, spanHi, 12);
  para(side, txt.overshootNote(Math.round(over.max[0]!), keyHi[0]!));
  const s = surface();
  const markerDots = new Dots({ capacity: 4, size: 20, color: color('key') });
  markerDots.setPoints(MARKERS.flat(), 4);
  const floor = new Polyline({ capacity: 5, width: 2, color: s.faint });
  floor.setPoints2([
    [-1.2, -0.6, -1.2],
    [1.2, -0.6, -1.2],
    [1.2, -0.6, 1.2],
    [-1.2, -0.6, 1.2],
    [-1.2, -0.6, -1.2],
  ]);
  const pathLine = new Polyline({ capacity: MAX_PATH, width: 4, color: color('accent') });
  const drop = new Polyline({ capacity: 2, width: 2, color: s.axis, opacity: 0.7 }); // cursor's shadow line to the floor
  space.add(floor, markerDots, pathLine, drop);
  MARKERS.forEach((m, i) =>
    new WorldLabel(space, `${String.fromCharCode(65 + i)}: ${txt.poses[i]}`, color('key')).set([
      m[0]!,
      m[1]! + 0.18,
      m[2]!,
    ]),
  );

  // Key-pose thumbnails big and solid enough to read from the back of the room (not hairlines).
  const thumbs = POSES.map(
    (_, i) => new RigFigure(color('key'), { width: 5, scale: 0.55, offset: THUMBS[i], opacity: 0.85 }),
  );
  thumbs.forEach((t, i) => {
    t.setPose(POSES[i]!);
    // above the thumbnail's root, kept off the panel's left edge (A's root is at x = −1.75, the edge at −1.9)
    new WorldLabel(posePanel, `${String.fromCharCode(65 + i)}`, color('key')).set([
      Math.max(-1.68, THUMBS[i]![0] - 0.12),
      THUMBS[i]![1] + 0.3,
    ]);
  });
  const figure = new RigFigure(color('object'));
  posePanel.add(...thumbs.flatMap((t) => t.objects), ...figure.objects);

  let recording = false;
  let lastRec = 0;
  const dropXyz = new Float64Array(6); // the cursor and its foot on the floor
  const showPose = (pos: readonly number[]): void => {
    const pose = blend(pos);
    figure.setPose(pose);
    dropXyz[0] = dropXyz[3] = pos[0]!;
    dropXyz[1] = pos[1]!;
    dropXyz[4] = -0.6;
    dropXyz[2] = dropXyz[5] = pos[2]!;
    drop.setPoints(dropXyz, 2);
    let angles = '';
    for (let i = 2; i < pose.length; i++) angles += (i > 2 ? ', ' : '') + formatAvar(i, pose[i]!);
    poseOut.set(`θ = (${angles})`);
    const out = [2, 3, 4].flatMap((i, k) =>
      pose[i]! > keyHi[k]! + 0.5 || pose[i]! < keyLo[k]! - 0.5
        ? [txt.beyondKey(ANGLES[k]!, formatAvar(i, pose[i]!), keyLo[k]!, keyHi[k]!)]
        : [],
    );
    const text = out.length ? txt.overshootHere(out) : '';
    if (beyond.textContent !== text) beyond.textContent = text;
    // played back, the cursor moves every tick: describe where it rests, not each step
    if (!clock.playing) {
      posePanel.describe(txt.describePose(pos.map((v) => v.toFixed(2)).join(', '), angles));
    }
    space.invalidate();
    posePanel.invalidate();
  };
  // Where the cursor is drawn: the param, or during playback the point the performance replays.
  let shown: readonly number[] = ctx.params.cursor[0]!;
  const cursor = new Handle(space, {
    label: txt.cursor,
    get: () => shown,
    min: CURSOR_BOX.min,
    max: CURSOR_BOX.max,
    color: color('object'),
    // A plain drag moves the cursor in x and y only; depth is the slider's (a drag on the screen
    // plane would change z too, unasked). The point is where the pointer's ray from the eye meets
    // the cursor's plane z = const, so it stays under the pointer however the view is tilted.
    constrain: (q) => {
      const z = ctx.params.cursor[0]![2]!;
      const eye = space.camera.position;
      const hit = rayAtZ([eye.x, eye.y, eye.z], q, z) ?? [q[0]!, q[1]!, z];
      return hit.map((v, i) => Math.min(CURSOR_BOX.max[i]!, Math.max(CURSOR_BOX.min[i]!, v)));
    },
    onMove: (q, phase) => {
      clock.pause();
      const patch: { cursor: number[][]; path?: number[][] } = { cursor: [q] };
      const now = performance.now();
      const last = ctx.params.path[ctx.params.path.length - 1];
      const moved = !last || Math.hypot(...q.map((v, d) => v - last[d]!)) > 0.01;
      if (
        recording &&
        moved &&
        ctx.params.path.length < MAX_PATH &&
        (now - lastRec > 60 || phase === 'end')
      ) {
        lastRec = now;
        patch.path = [...ctx.params.path, q];
      }
      ctx.set(patch, { commit: phase === 'end' });
    },
  });
  const stopRecord = (): void => {
    recording = false;
    rec.setAttribute('aria-pressed', 'false');
    rec.textContent = txt.record;
    rebuild();
  };
  const toggleRecord = (): void => {
    if (recording) return stopRecord();
    recording = true;
    clock.pause();
    rec.setAttribute('aria-pressed', 'true');
    rec.textContent = txt.stopRecording;
    ctx.set({ path: [ctx.params.cursor[0]!] }, { commit: true });
  };

  // The performance as a curve, built when the recorded path changes, not on every tick.
  let performed: { path: readonly (readonly number[])[]; curve: Curve } | null = null;
  const playback = (t: number): void => {
    const path = ctx.params.path;
    if (path.length < 2 || !clock.playing) return;
    if (performed?.path !== path) performed = { path, curve: linearSpline(path) };
    const pos = performed.curve.at(t); // the performance, replayed at a steady pace
    shown = pos;
    cursor.refresh();
    showPose(pos);
  };
  // Where playback stops (the end, or a pause), say where the cursor rests.
  clock.onState(() => {
    if (!clock.playing) showPose(shown);
  });
  const rebuild = (): void => {
    const { cursor: c, path } = ctx.params;
    pathLine.setPoints2(path);
    play.disabled = path.length < 2;
    recOut.set(txt.recordedValue(path.length, MAX_PATH, recording));
    depth.value = String(c[0]![2]);
    if (!clock.playing) {
      shown = c[0]!;
      cursor.refresh();
      showPose(c[0]!);
    }
    space.describe(txt.describeSpace(txt.poses, c[0]!.map((v) => v.toFixed(2)).join(', '), path.length));
  };
  clock.onTick(playback);
  ctx.onParams(rebuild);
  rebuild();
}
