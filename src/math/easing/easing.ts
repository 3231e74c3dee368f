import { checkOrdered, checkUnitInterval, clamp01 } from '../checks';

/** Speed control: normalised distance along the path as a function of normalised time. */

/** distance(t) in [0, 1] with distance(0) = 0 and distance(1) = 1 exactly; t is clamped to [0, 1]. */
export interface SpeedProfile {
  distance(t: number): number;
  /** d distance / dt. */
  velocity(t: number): number;
  /** d² distance / dt²; 0 outside the phases; finite or ±Infinity, never NaN. */
  acceleration(t: number): number;
  /** Largest velocity on [0, 1] (comparison slide). */
  readonly peakVelocity: number;
  /** Largest |acceleration| on the open phases (jumps of velocity at phase ends not counted). */
  readonly peakAcceleration: number;
}

/** Constant speed: s = t, the lecture's "too simple" profile. */
export const constantSpeed: SpeedProfile = {
  distance: (t) => clamp01(t),
  velocity: () => 1,
  acceleration: () => 0,
  peakVelocity: 1,
  peakAcceleration: 0,
};

/** Sine ease-in/ease-out: s(t) = ½ sin(tπ − π/2) + ½. */
export const sineEase: SpeedProfile = {
  distance(t) {
    const x = clamp01(t);
    if (x === 0 || x === 1) return x;
    return 0.5 * Math.sin(x * Math.PI - Math.PI / 2) + 0.5;
  },
  velocity: (t) => (Math.PI / 2) * Math.sin(clamp01(t) * Math.PI),
  acceleration: (t) => ((Math.PI * Math.PI) / 2) * Math.cos(clamp01(t) * Math.PI),
  peakVelocity: Math.PI / 2,
  peakAcceleration: (Math.PI * Math.PI) / 2,
};

/** A sine/linear ease with its normalising factor f. */
export interface SineLinearEase extends SpeedProfile {
  readonly k1: number;
  readonly k2: number;
  /** f = k1·2/π + k2 − k1 + (1 − k2)·2/π: the distance before normalisation. */
  readonly f: number;
}

/**
 * Parent's sine–linear–sine ease: a quarter sine period to k1 (scaled so velocity is continuous),
 * constant velocity 1/f to k2, a quarter sine period down to 0 at t = 1. k1 = 0 or k2 = 1 drop a phase.
 */
export function sineLinearEase(k1: number, k2: number): SineLinearEase {
  checkUnitInterval('sineLinearEase', { k1, k2 });
  checkOrdered('sineLinearEase', 'k1', k1, 'k2', k2);
  const twoPi = 2 / Math.PI;
  const f = k1 * twoPi + k2 - k1 + (1 - k2) * twoPi;
  const out = 1 - k2;
  return {
    k1,
    k2,
    f,
    distance(t) {
      const x = clamp01(t);
      if (x === 0 || x === 1) return x;
      let d: number;
      if (x < k1) d = k1 * twoPi * (Math.sin((x / k1) * (Math.PI / 2) - Math.PI / 2) + 1);
      else if (x <= k2) d = k1 * twoPi + x - k1;
      else d = k1 * twoPi + k2 - k1 + out * twoPi * Math.sin(((x - k2) / out) * (Math.PI / 2));
      return Math.min(1, Math.max(0, d / f));
    },
    velocity(t) {
      const x = clamp01(t);
      if (x < k1) return Math.sin((x / k1) * (Math.PI / 2)) / f;
      if (x <= k2) return 1 / f;
      return Math.cos(((x - k2) / out) * (Math.PI / 2)) / f;
    },
    acceleration(t) {
      const x = clamp01(t);
      if (x < k1) return ((Math.PI / (2 * k1)) * Math.cos((x / k1) * (Math.PI / 2))) / f;
      if (x <= k2) return 0;
      return (-(Math.PI / (2 * out)) * Math.sin(((x - k2) / out) * (Math.PI / 2))) / f;
    },
    peakVelocity: 1 / f,
    peakAcceleration: Math.max(k1 > 0 ? Math.PI / (2 * k1 * f) : 0, out > 0 ? Math.PI / (2 * out * f) : 0),
  };
}

/** A parabolic ease with its constants (A·t1 = D·(1 − t2) = v0). */
export interface ParabolicEase extends SpeedProfile {
  readonly t1: number;
  readonly t2: number;
  /** Cruise velocity v0 = 2 / (1 + t2 − t1). */
  readonly v0: number;
  /** Acceleration v0/t1 (Infinity for t1 = 0: an instantaneous start). */
  readonly A: number;
  /** Deceleration magnitude v0/(1 − t2) (Infinity for t2 = 1); acceleration(t) is −D there. */
  readonly D: number;
}

/** Constant acceleration A to t1, constant velocity v0 to t2, constant deceleration D to 1. */
export function parabolicEase(t1: number, t2: number): ParabolicEase {
  checkUnitInterval('parabolicEase', { t1, t2 });
  checkOrdered('parabolicEase', 't1', t1, 't2', t2);
  const v0 = 2 / (1 + t2 - t1); // the area under v(t) must be 1
  const A = v0 / t1;
  const D = v0 / (1 - t2);
  const tail = 1 - t2;
  return {
    t1,
    t2,
    v0,
    A,
    D,
    distance(t) {
      const x = clamp01(t);
      if (x === 0 || x === 1) return x;
      let d: number;
      if (x < t1) d = (v0 * x * x) / (2 * t1);
      else if (x <= t2) d = (v0 * t1) / 2 + v0 * (x - t1);
      else d = 1 - (v0 * (1 - x) * (1 - x)) / (2 * tail);
      return Math.min(1, Math.max(0, d));
    },
    velocity(t) {
      const x = clamp01(t);
      if (x < t1) return (v0 * x) / t1;
      if (x <= t2) return v0;
      return (v0 * (1 - x)) / tail;
    },
    acceleration(t) {
      const x = clamp01(t);
      if (x < t1) return A;
      if (x <= t2) return 0;
      return -D;
    },
    peakVelocity: v0,
    peakAcceleration: Math.max(t1 > 0 ? A : 0, tail > 0 ? D : 0),
  };
}

/** Largest velocity of a profile (the closed-form value carried by the profile). */
export function peakVelocity(profile: SpeedProfile): number {
  return profile.peakVelocity;
}

/** Largest |acceleration| of a profile within its phases. */
export function peakAcceleration(profile: SpeedProfile): number {
  return profile.peakAcceleration;
}
