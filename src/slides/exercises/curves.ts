import {
  bezierSpline,
  continuityAt,
  catmullRomSpline,
  distanceFromPolyline,
  equallySpaced,
  hermiteSpline,
  highestPoint,
  lagrange,
  lagrangeCoefficients,
  largestError,
  missDistance,
  runge,
} from '../../math';
import { fmt, type ExerciseLogic, type Verdict } from './types';

/** The exercises of the curves part of the lecture: each check computed by src/math from the state. */

type Pts = number[][];
const verdict = (correct: boolean, why: string): Verdict => ({ correct, why });

/**
 * bezier-composite: the joint p4 G1 but not C1, the lecture's distinction: the tangents on both sides
 * point the same way (within 1°) but their lengths differ (speed ratio outside [0.8, 1.25]).
 */
export const G1_DEGREES = 1;
export const SPEED_RATIO = 1.25;
export const bezierG1: ExerciseLogic<{ p: Pts }> = {
  id: 'bezier-g1',
  check({ p }) {
    const c = continuityAt(bezierSpline(p), 0.5, 1 - Math.cos((G1_DEGREES * Math.PI) / 180));
    const [l, r] = [c.left[1]!, c.right[1]!];
    const [nl, nr] = [Math.hypot(...l), Math.hypot(...r)];
    if (nl === 0 || nr === 0) return verdict(false, 'A leg has zero length (p3 or p5 on p4): the tangent has no direction there.');
    const deg = (Math.acos(Math.max(-1, Math.min(1, (l[0]! * r[0]! + l[1]! * r[1]!) / (nl * nr)))) * 180) / Math.PI;
    const ratio = nr / nl;
    if (!c.g1) return verdict(false, `The tangents differ by ${fmt(deg, 1)}° (allowed ${G1_DEGREES}°): the joint has a corner, not even G1.`);
    if (ratio <= SPEED_RATIO && ratio >= 1 / SPEED_RATIO)
      return verdict(false, `Same direction (${fmt(deg, 1)}°), but the speed ratio ${fmt(ratio, 2)} is within [${fmt(1 / SPEED_RATIO, 2)}, ${SPEED_RATIO}]: that is (nearly) C1. Make one leg clearly longer.`);
    return verdict(true, `Same direction (${fmt(deg, 1)}° apart) with speed ratio ${fmt(ratio, 2)}: G1 (geometrically smooth) but P′ jumps, so not C1.`);
  },
  // p5 on the ray from p3 through p4, its leg twice (or half) as long; where that leaves the panel,
  // p3 moved to half of p5's leg; where that leaves too, both placed on a short line towards the centre
  solution({ p }) {
    const [p3, p4, p5] = [p[2]!, p[3]!, p[4]!];
    const leg = p4.map((x, d) => x - p3[d]!);
    const inside = (q: readonly number[]): boolean => q.every((x) => Math.abs(x) <= 2);
    const q = p.map((x) => x.slice());
    for (const k of [2, 0.5, 0.25]) {
      const at = p4.map((x, d) => x + k * leg[d]!);
      if (Math.hypot(...leg) > 1e-6 && inside(at)) {
        q[4] = at;
        return { p: q };
      }
    }
    const back = p4.map((x, d) => x - 0.5 * (p5[d]! - x));
    if (Math.hypot(...p5.map((x, d) => x - p4[d]!)) > 1e-6 && inside(back)) {
      q[2] = back;
      return { p: q };
    }
    const n = Math.hypot(...p4) || 1;
    const e = Math.hypot(...p4) > 1e-9 ? p4.map((x) => -x / n) : [1, 0];
    q[2] = p4.map((x, d) => x - 0.2 * e[d]!);
    q[4] = p4.map((x, d) => x + 0.4 * e[d]!);
    return { p: q };
  },
};

/** hermite: tangents such that the segment passes within 0.05 of a target point. */
export const HERMITE_TARGET: readonly number[] = [0.5, -0.6];
export const HERMITE_TOLERANCE = 0.05;
const T_LIMIT = 20;
export const hermiteThrough: ExerciseLogic<{ p: Pts; t: Pts }> = {
  id: 'hermite-through',
  check({ p, t }) {
    const miss = missDistance(hermiteSpline(p, t), [HERMITE_TARGET], 2000);
    return miss <= HERMITE_TOLERANCE
      ? verdict(true, `The curve passes ${fmt(miss)} from the target (allowed ${HERMITE_TOLERANCE}).`)
      : verdict(false, `The curve's nearest point is ${fmt(miss)} from the target (allowed ${HERMITE_TOLERANCE}).`);
  },
  // P(½) = (p1 + p2)/2 + (P′(0) − P′(1))/8: keep the sum of the tangents, set their difference.
  solution({ p, t }) {
    const mid = p[0]!.map((x, d) => (x + p[1]![d]!) / 2);
    const diff = HERMITE_TARGET.map((x, d) => 8 * (x - mid[d]!));
    const sum = t[0]!.map((x, d) => x + t[1]![d]!);
    const fits = sum.every((s, d) => Math.abs(s) + Math.abs(diff[d]!) <= 2 * T_LIMIT);
    // tangents beyond the slide's ±20: their sum 0 instead (|diff|/2 ≤ 4·3.6 always fits)
    const base = fits ? sum : sum.map(() => 0);
    return { t: [base.map((s, d) => (s + diff[d]!) / 2), base.map((s, d) => (s - diff[d]!) / 2)] };
  },
  marks: () => [HERMITE_TARGET],
};

/** lagrange: three points whose parabola is a straight line, |a| ≤ 0.02. */
export const LINE_TOLERANCE = 0.02;
export const lagrangeLine: ExerciseLogic<{ pts: Pts }> = {
  id: 'lagrange-line',
  check({ pts }) {
    const u = pts.map((q) => q[0]!);
    if (Math.min(Math.abs(u[1]! - u[0]!), Math.abs(u[2]! - u[1]!), Math.abs(u[2]! - u[0]!)) < 1e-6)
      return verdict(false, 'Two points share the same u: no parabola passes through them.');
    const { coefficients } = lagrangeCoefficients(u, pts.map((q) => [q[1]!]));
    const [a, b, c] = coefficients[0]! as [number, number, number];
    return Math.abs(a) <= LINE_TOLERANCE
      ? verdict(true, `a = ${fmt(a)}: the u² term is gone (allowed |a| ≤ ${LINE_TOLERANCE}), x(u) is the line ${fmt(b)}u + ${fmt(c)}.`)
      : verdict(false, `a = ${fmt(a)}: the parabola still bends (needs |a| ≤ ${LINE_TOLERANCE}).`);
  },
  // the middle point onto the chord of the outer two
  solution({ pts }) {
    const [a, b, c] = pts as [number[], number[], number[]];
    const w = (b[0]! - a[0]!) / (c[0]! - a[0]! || 1);
    return { pts: [a.slice(), [b[0]!, a[1]! + w * (c[1]! - a[1]!)], c.slice()] };
  },
};

/** lagrange-wiggle: the lowest degree n (2..12) at which P_n's largest error exceeds 1.5. */
export const WIGGLE_LIMIT = 1.5;
export const DEGREES = { min: 2, max: 12 } as const;
export function wiggle(n: number): number {
  const knots = equallySpaced(n);
  const P = lagrange(knots, knots.map((x) => [runge(x)]));
  return largestError(runge, (x) => P(x)[0]!).error;
}
const firstPast = (): number => {
  for (let n = DEGREES.min; n <= DEGREES.max; n++) if (wiggle(n) > WIGGLE_LIMIT) return n;
  return DEGREES.max;
};
export const lagrangeDegree: ExerciseLogic<{ degree: number }> = {
  id: 'lagrange-degree',
  check({ degree }) {
    const e = wiggle(degree);
    if (e <= WIGGLE_LIMIT) return verdict(false, `P${degree}'s largest error is ${fmt(e)}: not above ${WIGGLE_LIMIT} yet.`);
    for (let n = DEGREES.min; n < degree; n++) {
      const en = wiggle(n);
      if (en > WIGGLE_LIMIT) return verdict(false, `P${degree} errs by ${fmt(e)}, but a lower degree already does: P${n} errs by ${fmt(en)}.`);
    }
    return verdict(true, `P${degree} errs by ${fmt(e)} > ${WIGGLE_LIMIT}, and every lower degree stays at or below ${WIGGLE_LIMIT} (P${degree - 1}: ${fmt(wiggle(degree - 1))}).`);
  },
  solution: () => ({ degree: firstPast() }),
};

/** catmull-rom: the largest tension (on the slider's 0.05 steps) staying within 0.07 of the polygon. */
export const BAND = 0.07;
export const TENSION_STEP = 0.05;
type CrState = { p: Pts; s: number; ends: 'extrapolate' | 'extra points'; extra: Pts };
const stray = (v: CrState, s: number): number =>
  distanceFromPolyline(
    catmullRomSpline(v.p, { tension: s, ends: v.ends === 'extrapolate' ? 'extrapolate' : { before: v.extra[0]!, after: v.extra[1]! } }),
    v.p,
  );
export const catmullRomBand: ExerciseLogic<CrState> = {
  id: 'catmull-rom-band',
  check(v) {
    const d = stray(v, v.s);
    if (d > BAND) return verdict(false, `At s = ${fmt(v.s, 2)} the curve strays ${fmt(d)} from the polygon: outside the band of ${BAND}.`);
    const next = Math.round((v.s + TENSION_STEP) * 100) / 100;
    if (next <= 1) {
      const dn = stray(v, next);
      if (dn <= BAND) return verdict(false, `At s = ${fmt(v.s, 2)} it stays inside (${fmt(d)}), but so does s = ${fmt(next, 2)} (${fmt(dn)}): a larger tension fits.`);
    }
    return verdict(true, `At s = ${fmt(v.s, 2)} the curve strays ${fmt(d)} ≤ ${BAND}; ${next <= 1 ? `at s = ${fmt(next, 2)} it strays ${fmt(stray(v, next))}, outside.` : 'no larger tension exists.'}`);
  },
  solution(v) {
    let best = 0;
    for (let k = 0; k <= 20; k++) if (stray(v, k * TENSION_STEP) <= BAND) best = k * TENSION_STEP;
    return { s: Math.round(best * 100) / 100 };
  },
};

/** bezier: u at the highest point of the curve, height within 0.002 of the top. */
export const PEAK_TOLERANCE = 0.002;
export const bezierPeak: ExerciseLogic<{ p: Pts; u: number }> = {
  id: 'bezier-peak',
  check({ p, u }) {
    const c = bezierSpline(p);
    const top = highestPoint(c);
    const y = c.at(u)[1]!;
    const below = top.value - y;
    return below <= PEAK_TOLERANCE
      ? verdict(true, `P(${fmt(u, 2)}) is at height ${fmt(y)}, ${fmt(below)} below the top ${fmt(top.value)} (allowed ${PEAK_TOLERANCE}).`)
      : verdict(false, `P(${fmt(u, 2)}) is at height ${fmt(y)}, ${fmt(below)} below the curve's top (allowed ${PEAK_TOLERANCE}); y′(u) is ${c.derivative(u)[1]! > 0 ? 'positive: go on' : 'negative: go back'}.`);
  },
  solution({ p }) {
    return { u: Math.round(highestPoint(bezierSpline(p)).u * 100) / 100 };
  },
};
