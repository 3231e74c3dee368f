import { clamp01 } from '../checks';
import { parabolicEase, sineEase, sineLinearEase, constantSpeed, type SpeedProfile } from './easing';

/**
 * Named speed curves for the designer: the lecture's eases and the names animators know from
 * easing libraries (Penner's easeInQuad, easeInOutCubic, …). easeInOutQuad is the parabolic ease
 * with t1 = t2 = ½ (accelerate half the time, decelerate the other half), easeInOutSine is the
 * lecture's sine ease, easeInQuad is a parabolic ease that never decelerates (t1 = t2 = 1).
 */

/** A polynomial ease given by its s, v, a (t clamped to [0, 1]); peaks in closed form. */
function poly(
  s: (t: number) => number,
  v: (t: number) => number,
  a: (t: number) => number,
  peakV: number,
  peakA: number,
): SpeedProfile {
  return {
    distance: (t) => {
      const x = clamp01(t);
      return x === 0 || x === 1 ? x : Math.min(1, Math.max(0, s(x)));
    },
    velocity: (t) => v(clamp01(t)),
    acceleration: (t) => a(clamp01(t)),
    peakVelocity: peakV,
    peakAcceleration: peakA,
  };
}

export const easeInCubic = poly(
  (t) => t * t * t,
  (t) => 3 * t * t,
  (t) => 6 * t,
  3,
  6,
);
export const easeOutCubic = poly(
  (t) => 1 - (1 - t) ** 3,
  (t) => 3 * (1 - t) ** 2,
  (t) => -6 * (1 - t),
  3,
  6,
);
/** 4t³ then 1 − (2 − 2t)³/2: v peaks at 3 in the middle, where a jumps from 12 to −12; a = 0 at the ends. */
export const easeInOutCubic = poly(
  (t) => (t < 0.5 ? 4 * t * t * t : 1 - (2 - 2 * t) ** 3 / 2),
  (t) => (t < 0.5 ? 12 * t * t : 3 * (2 - 2 * t) ** 2),
  (t) => (t < 0.5 ? 24 * t : -12 * (2 - 2 * t)),
  3,
  12,
);
/** Smoothstep 3t² − 2t³: the cubic Hermite ease, v = 6t(1 − t), a = 6 − 12t. */
export const smoothstep = poly(
  (t) => t * t * (3 - 2 * t),
  (t) => 6 * t * (1 - t),
  (t) => 6 - 12 * t,
  1.5,
  6,
);

export type PresetName =
  | 'constant'
  | 'sine'
  | 'sine+linear'
  | 'parabolic'
  | 'easeInQuad'
  | 'easeOutQuad'
  | 'easeInOutQuad'
  | 'easeInOutSine'
  | 'easeInCubic'
  | 'easeOutCubic'
  | 'easeInOutCubic'
  | 'smoothstep';

/** A preset: its profile and whether it starts and ends at rest (the designer pins v = 0 there). */
export interface Preset {
  readonly name: PresetName;
  readonly profile: SpeedProfile;
  readonly startsAtRest: boolean;
  readonly endsAtRest: boolean;
  /** What it is, in the lecture's terms. */
  readonly note: string;
}

export const PRESETS: readonly Preset[] = [
  {
    name: 'constant',
    profile: constantSpeed,
    startsAtRest: false,
    endsAtRest: false,
    note: 's = t: constant speed',
  },
  { name: 'sine', profile: sineEase, startsAtRest: true, endsAtRest: true, note: 'the sine ease' },
  {
    name: 'sine+linear',
    profile: sineLinearEase(0.25, 0.75),
    startsAtRest: true,
    endsAtRest: true,
    note: 'sine + linear, k1 = 0.25, k2 = 0.75',
  },
  {
    name: 'parabolic',
    profile: parabolicEase(0.3, 0.7),
    startsAtRest: true,
    endsAtRest: true,
    note: 'parabolic, t1 = 0.3, t2 = 0.7',
  },
  {
    name: 'easeInQuad',
    profile: parabolicEase(1, 1),
    startsAtRest: true,
    endsAtRest: false,
    note: 's = t²: parabolic with t1 = t2 = 1',
  },
  {
    name: 'easeOutQuad',
    profile: parabolicEase(0, 0),
    startsAtRest: false,
    endsAtRest: true,
    note: 's = 1 − (1 − t)²: parabolic with t1 = t2 = 0',
  },
  {
    name: 'easeInOutQuad',
    profile: parabolicEase(0.5, 0.5),
    startsAtRest: true,
    endsAtRest: true,
    note: 'parabolic with t1 = t2 = ½',
  },
  {
    name: 'easeInOutSine',
    profile: sineEase,
    startsAtRest: true,
    endsAtRest: true,
    note: 'the sine ease, by its library name',
  },
  { name: 'easeInCubic', profile: easeInCubic, startsAtRest: true, endsAtRest: false, note: 's = t³' },
  {
    name: 'easeOutCubic',
    profile: easeOutCubic,
    startsAtRest: false,
    endsAtRest: true,
    note: 's = 1 − (1 − t)³',
  },
  {
    name: 'easeInOutCubic',
    profile: easeInOutCubic,
    startsAtRest: true,
    endsAtRest: true,
    note: '4t³, then mirrored',
  },
  {
    name: 'smoothstep',
    profile: smoothstep,
    startsAtRest: true,
    endsAtRest: true,
    note: '3t² − 2t³ (cubic Hermite)',
  },
];

/** The designer's points for a profile: s at `n` equally spaced inner times, rounded to 1e-4 (the permalink's grid). */
export function presetPoints(p: SpeedProfile, n = 5): number[][] {
  return Array.from({ length: n }, (_, i) => {
    const t = (i + 1) / (n + 1);
    return [Math.round(t * 1e4) / 1e4, Math.round(p.distance(t) * 1e4) / 1e4];
  });
}
