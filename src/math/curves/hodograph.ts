import { checkPoints } from '../checks';
import { piecewiseCubic } from './piecewise';
import type { Curve, Point } from '../types';

/**
 * The hodograph P′(u) of a Bézier spline, itself a curve, plus its Bézier controls. A Curve, not a
 * PiecewiseCubic: it may jump at joints, and a PiecewiseCubic's knots and Hermite geometry assume it does not.
 */
export interface BezierHodograph extends Curve {
  /** Three per segment: segment i's quadratic uses controls[3i .. 3i + 2]. */
  readonly controls: readonly Point[];
}

/**
 * The derivative of a cubic Bézier spline (3n + 1 controls, as bezierSpline) as a curve over the same
 * global u: segment i is the quadratic Bézier with controls 3n(p_{k+1} − p_k), k = 3i .. 3i + 2 (for one
 * segment the lecture's 3(p2 − p1), 3(p3 − p2), 3(p4 − p3)); n because d/du = n d/du_local. At a joint
 * it jumps unless the spline is C1 there; like every Curve, it gives the right-hand value at the joint.
 */
export function bezierHodograph(controls: readonly Point[]): BezierHodograph {
  const fn = 'bezierHodograph';
  checkPoints(fn, 'controls', controls, 4);
  if ((controls.length - 1) % 3 !== 0) {
    throw new RangeError(`${fn}: needs 3n + 1 controls, got ${controls.length}`);
  }
  const n = (controls.length - 1) / 3;
  const legs = controls.slice(0, -1).map((p, k) => controls[k + 1]!.map((x, d) => 3 * n * (x - p[d]!)));
  const segs: number[][][] = [];
  const knots: Point[] = [];
  for (let i = 0; i < n; i++) {
    const [q0, q1, q2] = [legs[3 * i]!, legs[3 * i + 1]!, legs[3 * i + 2]!];
    // (1 − t)² q0 + 2t(1 − t) q1 + t² q2 in the power basis [t³, t², t, 1]
    const zero = q0.map(() => 0);
    const b = q0.map((x, d) => x - 2 * q1[d]! + q2[d]!);
    const c = q0.map((x, d) => 2 * (q1[d]! - x));
    segs.push([zero, b, c, q0.slice()]);
    knots.push(q0);
  }
  knots.push(legs[3 * n - 1]!);
  const {
    knots: _knots,
    coefficients: _coefficients,
    hermiteGeometry: _hermite,
    ...curve
  } = piecewiseCubic(knots, segs, 2);
  return { ...curve, controls: legs };
}
