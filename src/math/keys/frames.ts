import { checkInteger } from '../checks';

/** One frame of a keyframed shot: its number, where it sits on the curve, and whether it is a key. */
export interface Frame {
  readonly frame: number;
  /** The curve parameter of the frame, u = frame / last frame (keys land on u = i/(keys − 1)). */
  readonly u: number;
  readonly key: boolean;
}

/**
 * The frames of a shot with `keys` keys and `perGap` in-betweens between each pair of neighbouring
 * keys, evenly counted: key i is frame i·(perGap + 1), and every frame is one equal step of time.
 * With a curve whose segment i runs over u ∈ [i/(keys − 1), (i + 1)/(keys − 1)] (the splines of the
 * deck), a key frame sits exactly on its key. 5 keys with 4 in-betweens per gap: 21 frames, 16 in-betweens.
 */
export function keyframeSchedule(keys: number, perGap: number): Frame[] {
  const fn = 'keyframeSchedule';
  checkInteger(fn, 'keys', keys, 2);
  checkInteger(fn, 'perGap', perGap, 0);
  const step = perGap + 1;
  const last = (keys - 1) * step;
  return Array.from({ length: last + 1 }, (_, f) => ({
    frame: f,
    u: f === last ? 1 : f / last,
    key: f % step === 0,
  }));
}
