import {
  clampToRanges,
  clampToRangesInto,
  forwardKinematics,
  forwardKinematicsInto,
  rangeToUnit,
  unitToRange,
  unitToRangeInto,
} from '../../math';
import { Dots } from '../../scene/marks/dots';
import { Polyline } from '../../scene/marks/polyline';
import { AVARS } from './avars';
import { el } from './layout';
import './rig.css';
import kitText from './text';

/**
 * The small planar rig of the keyframing slides: a root (x, y) and a three-joint limb (shoulder,
 * elbow, wrist angles). Its 5 avars are one pose = one point in a 5-D parameter space, which is
 * the lecture's point: keys are points, in-betweens interpolate them. Forward kinematics here.
 */

/** Bone lengths, longest first, so the limb reads as upper arm, forearm, hand. */
const BONES = [0.75, 0.6, 0.32] as const;

/** Clamp every avar into its range (and non-finite values to its middle): a pose is always drawable. */
const clampPose = (pose: readonly number[]): number[] => clampToRanges(pose, AVARS);

const DEG = Math.PI / 180;

/**
 * Joint positions [root, elbow, wrist, tip] of a pose: θ1 is measured from +x, θ2 and θ3 relative to
 * the bone before (each joint turns everything after it); the formula is math's forwardKinematics.
 */
export function fk(pose: readonly number[]): [number, number][] {
  const q = clampPose(pose);
  return forwardKinematics([q[0]!, q[1]!], [q[2]! * DEG, q[3]! * DEG, q[4]! * DEG], BONES) as [
    number,
    number,
  ][];
}

/** Pose → [-1, 1]^5, so that metres and degrees weigh alike in parameter space (axes, arc length). */
export const toUnit = (pose: readonly number[]): number[] => rangeToUnit(pose, AVARS);

/** The inverse of toUnit. Every interpolation of the slides is affine invariant, so either space gives the same in-betweens. */
export const fromUnit = (v: ArrayLike<number>): number[] => unitToRange(v, AVARS);

/** fromUnit written into `out` (5 numbers), for a mover converted every frame. */
export const fromUnitInto = (v: ArrayLike<number>, out: Float64Array): Float64Array =>
  unitToRangeInto(v, AVARS, out);

/** Scratch of RigFigure.setPose (single-threaded, used and dropped within the call). */
const clamped = new Float64Array(AVARS.length);
const rootXY = [0, 0];
const jointAngles = [0, 0, 0];
const joints = new Float64Array(2 * (BONES.length + 1));

export function formatAvar(i: number, v: number): string {
  const a = AVARS[i]!;
  return a.unit === '°' ? `${Math.round(v)}°` : v.toFixed(2);
}

/** The rig drawn on a 2-D panel: bones as a thick line, joints as dots, root bigger. In-place updates. */
export class RigFigure {
  readonly bones: Polyline;
  readonly joints: Dots;
  private readonly xyz = new Float32Array(12);

  constructor(
    colour: string,
    opts: { width?: number; opacity?: number; scale?: number; offset?: readonly [number, number] } = {},
  ) {
    this.bones = new Polyline({
      capacity: 4,
      width: opts.width ?? 7,
      color: colour,
      opacity: opts.opacity ?? 1,
    });
    this.joints = new Dots({
      capacity: 4,
      size: (opts.width ?? 7) * 2.2,
      color: colour,
      opacity: opts.opacity ?? 1,
    });
    this.scale = opts.scale ?? 1;
    this.offset = opts.offset ?? [0, 0];
  }

  private readonly scale: number;
  private readonly offset: readonly [number, number];

  get objects(): [Polyline, Dots] {
    return [this.bones, this.joints];
  }

  /** Draw the rig at `pose` (avars, as in fk); runs every tick on some slides, so it allocates nothing. */
  setPose(pose: ArrayLike<number>): void {
    const q = clampToRangesInto(pose, AVARS, clamped);
    rootXY[0] = q[0]!;
    rootXY[1] = q[1]!;
    jointAngles[0] = q[2]! * DEG;
    jointAngles[1] = q[3]! * DEG;
    jointAngles[2] = q[4]! * DEG;
    const j = forwardKinematicsInto(rootXY, jointAngles, BONES, joints);
    for (let i = 0; i < 4; i++) {
      this.xyz[3 * i] = this.offset[0] + this.scale * j[2 * i]!;
      this.xyz[3 * i + 1] = this.offset[1] + this.scale * j[2 * i + 1]!;
      this.xyz[3 * i + 2] = 0;
    }
    this.bones.setPoints(this.xyz, 4);
    this.joints.setPoints(this.xyz, 3); // the tip needs no joint dot
  }

  setVisible(v: boolean): void {
    this.bones.visible = v;
    this.joints.visible = v;
  }

  setColor(c: string): void {
    this.bones.setColor(c);
    this.joints.setColor(c);
  }
}

/** Avar i's name in the language shown ("root x", "shoulder θ1"). */
export function avarName(i: number): string {
  const a = AVARS[i];
  return a ? kitText.avars[a.key] : '';
}

/**
 * One labelled range input per avar, in a compact grid. `onInput(i, value, commit)` fires while
 * dragging (commit false) and on release or key press (commit true); `set(pose)` follows the state.
 */
export function avarSliders(
  parent: HTMLElement,
  onInput: (index: number, value: number, commit: boolean) => void,
  prefix = 'avar',
): { set(pose: readonly number[]): void; setLegend(text: string): void } {
  const fs = el('fieldset', 'avar-sliders', parent);
  const legend = el('legend', '', fs, kitText.avars.legend);
  const uid = `${prefix}-${Math.random().toString(36).slice(2, 7)}`;
  const rows = AVARS.map((a, i) => {
    const lab = el('label', 'avar-name', fs, avarName(i));
    const input = el('input', '', fs);
    input.type = 'range';
    input.id = lab.htmlFor = `${uid}-${i}`;
    input.min = String(a.min);
    input.max = String(a.max);
    input.step = a.unit === '°' ? '1' : '0.01';
    const out = el('output', 'avar-value', fs);
    input.addEventListener('input', () => onInput(i, input.valueAsNumber, false));
    input.addEventListener('change', () => onInput(i, input.valueAsNumber, true));
    return { input, out };
  });
  return {
    set(pose) {
      rows.forEach(({ input, out }, i) => {
        const v = pose[i] ?? 0;
        if (input.valueAsNumber !== v) input.value = String(v);
        const text = formatAvar(i, v);
        out.textContent = text;
        input.setAttribute('aria-valuetext', `${avarName(i)} ${text}`);
      });
    },
    setLegend(text) {
      legend.textContent = text;
    },
  };
}

/** Radio buttons "Key 1 … Key n" for picking which key the avar sliders edit. */
export function keyPicker(
  parent: HTMLElement,
  count: number,
  onPick: (index: number) => void,
  colours?: readonly string[],
  legend = kitText.avars.editKey,
): { set(index: number): void } {
  const fs = el('fieldset', 'control control-choices key-picker', parent);
  el('legend', '', fs, legend);
  const name = `keypick-${Math.random().toString(36).slice(2, 7)}`;
  const inputs = Array.from({ length: count }, (_, i) => {
    const lab = el('label', '', fs);
    const input = el('input', '', lab);
    input.type = 'radio';
    input.name = name;
    const span = el('span', '', lab, kitText.avars.pick(i + 1));
    if (colours?.[i]) span.style.color = colours[i]!;
    input.addEventListener('change', () => {
      if (input.checked) onPick(i);
    });
    return input;
  });
  return {
    set(index) {
      inputs.forEach((inp, i) => (inp.checked = i === index));
    },
  };
}
