import { BEZIER, HERMITE, catmullRom } from './basis';
import { checkFinite, checkPoint, checkPoints } from '../checks';
import { matrixTimesPoints } from '../matrix';
import { piecewiseCubic } from './piecewise';
import type { PiecewiseCubic } from './piecewise';
import type { Point } from '../types';

/** Composite curves of the lecture, all over global u in [0, 1] with segment i on [i/n, (i+1)/n]. */

/** Power coefficients of one Hermite segment from [P(0), P(1), P'(0), P'(1)] (tangents in local u). */
export function hermiteCoefficients(p0: Point, p1: Point, t0: Point, t1: Point): number[][] {
  return matrixTimesPoints(HERMITE, [p0, p1, t0, t1]);
}

/** Straight segments (1 − u) p_i + u p_{i+1}: C0 only. Passes through points[i] at u = i/(m − 1). */
export function linearSpline(points: readonly Point[]): PiecewiseCubic {
  checkPoints('linearSpline', 'points', points, 2);
  const segs = points.slice(1).map((q, i) => {
    const p = points[i]!;
    const zero = p.map(() => 0);
    return [zero, zero, q.map((x, d) => x - p[d]!), p.slice()];
  });
  return piecewiseCubic(points, segs, 1);
}

/** A Hermite spline plus the tangents it was built from. */
export interface HermiteSpline extends PiecewiseCubic {
  /** Per segment i: [P'(0), P'(1)] of that segment, in local u (global derivative = n × these). */
  readonly segmentTangents: readonly (readonly [Point, Point])[];
}

/**
 * Cubic Hermite spline through `points`. `tangents` are local dP/du_local (the lecture's P'(0), P'(1)
 * of each segment, so the global derivative is n times larger): either one per point (shared by the two
 * segments meeting there: C1) or 2(m − 1) in segment order [P'_0(0), P'_0(1), P'_1(0), ...] (G1 or kinks).
 */
export function hermiteSpline(points: readonly Point[], tangents: readonly Point[]): HermiteSpline {
  const fn = 'hermiteSpline';
  checkPoints(fn, 'points', points, 2);
  checkPoints(fn, 'tangents', tangents, 1);
  const m = points.length;
  const dim = points[0]!.length;
  if (tangents[0]!.length !== dim) {
    throw new RangeError(`${fn}: tangents have dimension ${tangents[0]!.length}, points have ${dim}`);
  }
  const perKnot = tangents.length === m;
  if (!perKnot && tangents.length !== 2 * (m - 1)) {
    throw new RangeError(
      `${fn}: needs one tangent per point (${m}) or two per segment (${2 * (m - 1)}), got ${tangents.length}`,
    );
  }
  const pairs: [Point, Point][] = [];
  for (let i = 0; i < m - 1; i++) {
    pairs.push(perKnot ? [tangents[i]!, tangents[i + 1]!] : [tangents[2 * i]!, tangents[2 * i + 1]!]);
  }
  const segs = pairs.map(([t0, t1], i) => hermiteCoefficients(points[i]!, points[i + 1]!, t0, t1));
  return { ...piecewiseCubic(points, segs, 3), segmentTangents: pairs };
}

/** A Bézier spline plus its control polygon. */
export interface BezierSpline extends PiecewiseCubic {
  readonly controls: readonly Point[];
}

/** Cubic Bézier segments from 3n + 1 controls; segment i uses controls[3i .. 3i + 3], passes through controls[3i]. */
export function bezierSpline(controls: readonly Point[]): BezierSpline {
  const fn = 'bezierSpline';
  checkPoints(fn, 'controls', controls, 4);
  if ((controls.length - 1) % 3 !== 0) {
    throw new RangeError(`${fn}: needs 3n + 1 controls, got ${controls.length}`);
  }
  const n = (controls.length - 1) / 3;
  const segs: number[][][] = [];
  const knots: Point[] = [];
  for (let i = 0; i < n; i++) {
    segs.push(matrixTimesPoints(BEZIER, controls.slice(3 * i, 3 * i + 4)));
    knots.push(controls[3 * i]!);
  }
  knots.push(controls[3 * n]!);
  return { ...piecewiseCubic(knots, segs, 3), controls: controls.map((p) => p.slice()) };
}

/** How a Catmull-Rom spline gets its first and last tangent. */
export type CatmullRomEnds = 'extrapolate' | 'duplicate' | { readonly before: Point; readonly after: Point };

/** Options of catmullRomSpline: the lecture's tension s (default 1/2) and the end rule. */
export interface CatmullRomOptions {
  readonly tension?: number;
  readonly ends?: CatmullRomEnds;
}

/** A Catmull-Rom spline plus its derived Hermite data. */
export interface CatmullRomSpline extends PiecewiseCubic {
  readonly tension: number;
  /** The phantom points p0 and p_{n+1} actually used at the ends. */
  readonly before: Point;
  readonly after: Point;
  /** Hermite tangent at every point, s(p_{i+1} − p_{i−1}), in local u. */
  readonly tangents: readonly Point[];
}

/**
 * Catmull-Rom spline through `points`: Hermite with tangents tension·(p_{i+1} − p_{i−1}).
 * ends: 'extrapolate' uses phantoms 2p1 − p2 and 2pn − p(n−1) (as three.js does), 'duplicate' repeats
 * the end points, or give the lecture's extra control points { before: p0, after: p(n+1) }.
 */
export function catmullRomSpline(
  points: readonly Point[],
  options: CatmullRomOptions = {},
): CatmullRomSpline {
  const fn = 'catmullRomSpline';
  checkPoints(fn, 'points', points, 2);
  const tension = checkFinite(fn, 'tension', options.tension ?? 0.5);
  const ends = options.ends ?? 'extrapolate';
  const m = points.length;
  const dim = points[0]!.length;
  const first = points[0]!;
  const last = points[m - 1]!;
  let before: Point;
  let after: Point;
  if (ends === 'extrapolate') {
    before = first.map((x, d) => 2 * x - points[1]![d]!);
    after = last.map((x, d) => 2 * x - points[m - 2]![d]!);
  } else if (ends === 'duplicate') {
    before = first.slice();
    after = last.slice();
  } else if (typeof ends === 'object' && ends !== null) {
    before = checkPoint(fn, 'ends.before', ends.before, dim).slice();
    after = checkPoint(fn, 'ends.after', ends.after, dim).slice();
  } else {
    throw new TypeError(
      `${fn}: ends must be 'extrapolate', 'duplicate' or { before, after }, got ${String(ends)}`,
    );
  }
  const ext = [before, ...points, after];
  const basis = catmullRom(tension);
  const segs: number[][][] = [];
  for (let i = 0; i < m - 1; i++) segs.push(matrixTimesPoints(basis, ext.slice(i, i + 4)));
  const tangents = points.map((_, i) => ext[i + 2]!.map((x, d) => tension * (x - ext[i]![d]!)));
  return { ...piecewiseCubic(points, segs, 3), tension, before, after, tangents };
}
