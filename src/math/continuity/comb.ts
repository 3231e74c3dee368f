import { checkFinite, checkInteger } from '../checks';
import type { Curve, NumericArray, Side } from '../types';

/** Signed curvature of plane curves and the curvature comb that makes its jumps visible. */

const p = new Float64Array(2);
const d1 = new Float64Array(2);
const d2 = new Float64Array(2);

function checkPlane(fn: string, curve: Curve): void {
  if (curve?.dimension !== 2)
    throw new RangeError(`${fn}: curve must be 2-D, got dimension ${String(curve?.dimension)}`);
}

/** κ from the derivatives already in d1, d2: (x′y″ − y′x″)/|P′|³, 0 where the speed is 0 (undefined there). */
function kappa(): number {
  const s2 = d1[0]! * d1[0]! + d1[1]! * d1[1]!;
  if (!(s2 > 0)) return 0;
  const k = (d1[0]! * d2[1]! - d1[1]! * d2[0]!) / (s2 * Math.sqrt(s2));
  return Number.isFinite(k) ? k : 0;
}

/**
 * Curvature of a 2-D curve with its sign: > 0 where it turns left (counter-clockwise), < 0 where it
 * turns right; |κ| = 1/r of the osculating circle. One-sided at joints (default 'right'). No allocation.
 */
export function signedCurvature(curve: Curve, u: number, side: Side = 'right'): number {
  checkPlane('signedCurvature', curve);
  curve.derivativeInto(u, 1, d1, side);
  curve.derivativeInto(u, 2, d2, side);
  return kappa();
}

/** Writes (x, y, 0, …) at `at`, `stride` numbers; returns the next position. */
function put(out: NumericArray, at: number, stride: number, x: number, y: number): number {
  out[at] = x;
  out[at + 1] = y;
  for (let d = 2; d < stride; d++) out[at + d] = 0;
  return at + stride;
}

/** How the comb is written: 'pairs' [P, tip] per tooth (line segments), 'path' [P, tip, P] (one polyline). */
export type CombLayout = 'pairs' | 'path';

/**
 * The curvature comb: at `teeth` samples per segment (the first at the segment's start, the last at
 * its end, each one-sided, so a joint shows both curvatures) a tooth from P(u) to P(u) + scale·κ(u)·N(u),
 * N = the unit normal (−y′, x′)/|P′|. κN points to the centre of curvature: a negative scale draws the
 * teeth outside the bend, as combs usually are. Points go into `out` at `stride` numbers each (extra
 * coordinates 0); returns the number of points written. No allocation.
 */
export function curvatureCombInto(
  curve: Curve,
  teeth: number,
  scale: number,
  out: NumericArray,
  options: { readonly stride?: number; readonly layout?: CombLayout } = {},
): number {
  const fn = 'curvatureCombInto';
  checkPlane(fn, curve);
  checkInteger(fn, 'teeth', teeth, 2);
  checkFinite(fn, 'scale', scale);
  const stride = checkInteger(fn, 'options.stride', options.stride ?? 3, 2);
  const layout = options.layout ?? 'pairs';
  if (layout !== 'pairs' && layout !== 'path')
    throw new TypeError(`${fn}: options.layout must be 'pairs' or 'path', got ${String(layout)}`);
  const per = layout === 'pairs' ? 2 : 3;
  const n = curve.segments;
  const count = n * teeth * per;
  if (out.length < count * stride)
    throw new RangeError(`${fn}: out needs at least ${count * stride} numbers, got ${out.length}`);
  let at = 0;
  for (let i = 0; i < n; i++) {
    for (let j = 0; j < teeth; j++) {
      const last = j === teeth - 1;
      const u = last ? (i + 1) / n : (i + j / (teeth - 1)) / n;
      const side: Side = last ? 'left' : 'right';
      curve.derivativeInto(u, 0, p, side);
      curve.derivativeInto(u, 1, d1, side);
      curve.derivativeInto(u, 2, d2, side);
      const len = Math.hypot(d1[0]!, d1[1]!);
      const k = len > 0 ? (scale * kappa()) / len : 0;
      at = put(out, at, stride, p[0]!, p[1]!);
      at = put(out, at, stride, p[0]! - d1[1]! * k, p[1]! + d1[0]! * k);
      if (per === 3) at = put(out, at, stride, p[0]!, p[1]!);
    }
  }
  return count;
}

/**
 * The signed curvature along u for a plot κ(u): `perSegment` + 1 samples per segment, each segment's
 * ends one-sided, so a joint appears twice (left value, then right value) and a curvature jump is a
 * vertical step; a C2 joint is continuous, perhaps with a kink. u ascending (equal at a joint).
 */
export function signedCurvatureSamples(curve: Curve, perSegment: number): { u: number[]; kappa: number[] } {
  const fn = 'signedCurvatureSamples';
  checkPlane(fn, curve);
  checkInteger(fn, 'perSegment', perSegment, 1);
  const n = curve.segments;
  const u: number[] = [];
  const kappa: number[] = [];
  for (let i = 0; i < n; i++) {
    for (let j = 0; j <= perSegment; j++) {
      const x = (i + j / perSegment) / n;
      u.push(j === perSegment ? (i + 1) / n : x);
      kappa.push(signedCurvature(curve, u[u.length - 1]!, j === perSegment ? 'left' : 'right'));
    }
  }
  return { u, kappa };
}
