import { checkFinite, checkPoint, clamp01 } from '../checks';
import type { Curve, NumericArray, Point, SegmentLocation, Side } from '../types';

/** One circular arc (straight when the curvature is 0), given by its point and tangent at one end. */
export interface CircularArc {
  /** The 2-D point at the anchored end. */
  readonly point: Point;
  /** Direction of travel at that end, radians from +x. */
  readonly heading: number;
  /** Signed curvature 1/r: > 0 turns left (counter-clockwise), < 0 right, 0 straight. */
  readonly curvature: number;
  /** Arc length s of the piece, >= 0 (0: a point). */
  readonly length: number;
  /** Which end point and heading describe (default 'start'); that end is exact, the other computed. */
  readonly anchor?: 'start' | 'end';
}

/** A Curve of circular arcs plus the arcs it was built from (copies). */
export interface ArcCurve extends Curve {
  readonly arcs: readonly CircularArc[];
}

/** sin(x)/x, 1 at 0 (for tiny x, sin(x) = x to rounding, so no series is needed). */
const sinc = (x: number): number => (x === 0 ? 1 : Math.sin(x) / x);

/**
 * Arcs joined end to end in u: arc i of n covers [i/n, (i+1)/n] at constant speed n·length_i, so the
 * lecture's "two circular arcs" junction (tangent continuous, curvature jumping) is a two-arc curve.
 * Positions use the chord form q + s·sinc(κs/2)·(cos, sin)(φ + κs/2), stable for any κ including 0.
 * degree is 2: not a polynomial, but each arc is exactly a rational quadratic (a conic); 2 also makes
 * bendingEnergy's Gauss rule exact, as |P″|² is constant on each arc.
 */
export function circularArcs(arcs: readonly CircularArc[]): ArcCurve {
  const fn = 'circularArcs';
  if (!Array.isArray(arcs) || arcs.length === 0)
    throw new RangeError(`${fn}: needs at least 1 arc, got ${arcs?.length ?? 0}`);
  const stored = arcs.map((a, i): Required<CircularArc> => {
    const anchor = a.anchor ?? 'start';
    if (anchor !== 'start' && anchor !== 'end')
      throw new TypeError(`${fn}: arcs[${i}].anchor must be 'start' or 'end', got ${String(anchor)}`);
    const length = checkFinite(fn, `arcs[${i}].length`, a.length);
    if (length < 0) throw new RangeError(`${fn}: arcs[${i}].length must be >= 0, got ${length}`);
    return {
      point: checkPoint(fn, `arcs[${i}].point`, a.point, 2).slice(),
      heading: checkFinite(fn, `arcs[${i}].heading`, a.heading),
      curvature: checkFinite(fn, `arcs[${i}].curvature`, a.curvature),
      length,
      anchor,
    };
  });
  const n = stored.length;
  let segIndex = 0;
  let segT = 0;

  function locate(u: number, side: Side): void {
    const x = clamp01(u) * n;
    let i = Math.floor(x);
    if (i >= n) [i, segT] = [n - 1, 1];
    else segT = x - i;
    if (side === 'left' && segT === 0 && i > 0) [i, segT] = [i - 1, 1];
    segIndex = i;
  }

  /** d^order P / du^order on arc segIndex at segT, into out. */
  function evaluate<T extends NumericArray>(order: number, out: T, offset: number): T {
    const { point: q, heading: phi, curvature: k, length: L, anchor } = stored[segIndex]!;
    // arc length from the anchor: [0, L] from the start, [−L, 0] up to the end (0 at t = 1 exactly)
    const s = anchor === 'start' ? L * segT : L * segT - L;
    if (order === 0) {
      const r = s * sinc((k * s) / 2);
      const a = phi + (k * s) / 2;
      out[offset] = s === 0 ? q[0]! : q[0]! + r * Math.cos(a);
      out[offset + 1] = s === 0 ? q[1]! : q[1]! + r * Math.sin(a);
      return out;
    }
    // d^m/ds^m = κ^(m−1) × the unit tangent turned by (m − 1)·90°; d/du = n·L d/ds
    const a = phi + k * s;
    let x = Math.cos(a);
    let y = Math.sin(a);
    for (let m = 1; m < order; m++) [x, y] = [-y, x];
    const scale = L === 0 ? 0 : (n * L) ** order * k ** (order - 1); // a point: 0, not 0·∞
    out[offset] = scale === 0 ? 0 : scale * x; // a plain 0 where nothing turns, not −0
    out[offset + 1] = scale === 0 ? 0 : scale * y;
    return out;
  }

  function sided<T extends NumericArray>(name: string, u: number, order: number, out: T, side: Side): T {
    checkOrder(name, order);
    locate(u, side);
    return evaluate(order, out, 0);
  }

  return {
    dimension: 2,
    segments: n,
    degree: 2,
    arcs: stored,
    at: (u) => {
      locate(u, 'right');
      return evaluate(0, [0, 0], 0);
    },
    atInto(u, out, offset = 0) {
      locate(u, 'right');
      return evaluate(0, out, offset);
    },
    derivative: (u, order = 1) => sided('derivative', u, order, [0, 0], 'right'),
    derivativeSided: (u, order, side) => sided('derivativeSided', u, order, [0, 0], side),
    derivativeInto: (u, order, out, side = 'right') => sided('derivativeInto', u, order, out, side),
    segmentOf(u): SegmentLocation {
      locate(u, 'right');
      return { index: segIndex, localU: segT };
    },
  };
}

function checkOrder(fn: string, order: number): void {
  if (!Number.isInteger(order) || order < 0)
    throw new RangeError(`${fn}: order must be an integer >= 0, got ${order}`);
}
