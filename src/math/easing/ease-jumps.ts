import type { ParabolicEase, SineLinearEase, SpeedProfile } from './easing';

/**
 * Where an ease's acceleration jumps. The object rests before t = 0 and after t = 1 (a = 0 there),
 * so a profile whose acceleration is not 0 at an end jumps there; inside, the phases of a pieced ease
 * meet with equal velocity but not always equal acceleration. The lecture moves from the sine to the
 * parabolic ease because of acceleration: these are the numbers its slides draw and label.
 */

/** One jump of a(t) at time t, from the limit on the left to the limit on the right. */
export interface AccelerationJump {
  readonly t: number;
  readonly before: number;
  readonly after: number;
  /**
   * Velocity jump at t (an instant start or stop: k1 = 0, t1 = 0, …): a(t) is then an impulse of
   * this size, infinite for an instant, and `before`/`after` are the finite values either side.
   */
  readonly impulse: number;
}

/** |after − before|; Infinity for an impulse (a velocity jump). */
export function jumpSize(j: AccelerationJump): number {
  return j.impulse !== 0 ? Infinity : Math.abs(j.after - j.before);
}

function jump(t: number, before: number, after: number, impulse = 0): AccelerationJump {
  return { t, before, after, impulse };
}

/** The acceleration's one-sided limits at the phase ends, in closed form per kind of ease. */
function isSineLinear(p: SpeedProfile): p is SineLinearEase {
  return typeof (p as SineLinearEase).k1 === 'number' && typeof (p as SineLinearEase).f === 'number';
}
function isParabolic(p: SpeedProfile): p is ParabolicEase {
  return typeof (p as ParabolicEase).t1 === 'number' && typeof (p as ParabolicEase).v0 === 'number';
}

/**
 * The jumps of a(t) on the whole time line (rest before 0 and after 1), ascending in t; jumps of size 0
 * (a continuous join) are left out. Sine ease: 2 (π²/2 at each end). Sine+linear: 2 at the ends (the
 * sine quarters meet the cruise with a = 0). Parabolic: 4 (A, A, D, D), or 3 when t1 = t2.
 * A profile of another kind (the monotone designer, constant speed) is read at its ends only:
 * its velocity jumps at an end that does not start or stop at rest.
 */
export function accelerationJumps(p: SpeedProfile): AccelerationJump[] {
  const out: AccelerationJump[] = [];
  const push = (j: AccelerationJump): void => {
    if (j.impulse !== 0 || j.after !== j.before) out.push(j);
  };
  if (isParabolic(p)) {
    const { t1, t2, A, D, v0 } = p;
    if (t1 === 0) push(jump(0, 0, t2 > 0 ? 0 : -D, v0));
    else push(jump(0, 0, A));
    if (t1 > 0 && t1 === t2 && t2 < 1) push(jump(t1, A, -D));
    else {
      if (t1 > 0 && t1 < t2) push(jump(t1, A, 0));
      if (t2 < 1 && t2 > t1) push(jump(t2, 0, -D));
    }
    if (t2 === 1) push(jump(1, t1 < 1 ? 0 : A, 0, -v0));
    else push(jump(1, -D, 0));
    return out;
  }
  if (isSineLinear(p)) {
    const { k1, k2, f } = p;
    // The quarter sines reach the cruise with zero slope: a is continuous at k1 and k2.
    if (k1 === 0) push(jump(0, 0, 0, 1 / f));
    else push(jump(0, 0, Math.PI / (2 * k1 * f)));
    if (k2 === 1) push(jump(1, 0, 0, -1 / f));
    else push(jump(1, -Math.PI / (2 * (1 - k2) * f), 0));
    return out;
  }
  // Any other profile: its own values at the ends, against rest, and its kinks inside if it has any
  // (the designer's monotone cubic).
  // sin(π) is 1.2e-16, not 0: a velocity below rounding at an end is a start or stop at rest.
  const atRest = (v: number): number => (Math.abs(v) < 1e-12 ? 0 : v);
  const v0 = atRest(p.velocity(0));
  const v1 = atRest(p.velocity(1));
  push(jump(0, 0, p.acceleration(0), v0));
  const kinks = (p as { kinks?: readonly AccelerationJump[] }).kinks;
  if (kinks) for (const k of kinks) push(k);
  push(jump(1, p.acceleration(1), 0, -v1));
  return out;
}

/** a(t) on the whole time line: the profile's acceleration inside [0, 1], 0 (rest) outside. */
export function accelerationAtRest(p: SpeedProfile): (t: number) => number {
  return (t) => (t < 0 || t > 1 ? 0 : p.acceleration(t));
}

/** v(t) on the whole time line: the profile's velocity inside [0, 1], 0 (rest) outside. */
export function velocityAtRest(p: SpeedProfile): (t: number) => number {
  return (t) => (t < 0 || t > 1 ? 0 : p.velocity(t));
}

/**
 * Points (xs, ys) of f on [x0, x1] with its jumps drawn as vertical steps: each stretch between jumps
 * is sampled at its own points and ends on the jump's one-sided limits, so a step is exactly vertical
 * (two points at the same x) and never a steep slope between two samples. About `samples` points in all.
 */
export function stepSamples(
  f: (t: number) => number,
  jumps: readonly AccelerationJump[],
  x0: number,
  x1: number,
  samples = 240,
): { xs: number[]; ys: number[] } {
  if (!(x1 > x0)) throw new RangeError(`stepSamples: needs x0 < x1, got ${x0}, ${x1}`);
  const inside = jumps.filter((j) => j.t > x0 && j.t < x1);
  const edges = [x0, ...inside.map((j) => j.t), x1];
  const xs: number[] = [];
  const ys: number[] = [];
  for (let k = 0; k + 1 < edges.length; k++) {
    const a = edges[k]!;
    const b = edges[k + 1]!;
    const n = Math.max(2, Math.round((samples * (b - a)) / (x1 - x0)));
    const startY = k > 0 ? inside[k - 1]!.after : f(a);
    const endY = k + 1 < edges.length - 1 ? inside[k]!.before : f(b);
    xs.push(a);
    ys.push(startY);
    for (let i = 1; i < n; i++) {
      const x = a + ((b - a) * i) / n;
      xs.push(x);
      ys.push(f(x));
    }
    xs.push(b);
    ys.push(endY);
  }
  return { xs, ys };
}
