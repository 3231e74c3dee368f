import { checkInteger } from '../checks';
import type { Curve, NumericArray, Side } from '../types';

/**
 * Equal-u tick marks: the curve at u = 0, 1/n, 2/n, …, 1 with n = perSegment × segments (so every
 * knot is a tick). Equal steps in u are not equal steps along the curve: where the ticks bunch, the
 * parametric speed |P′(u)| is small (a Catmull-Rom spline with s = 0 stops at every point); where
 * they spread, it is large.
 */

const d = new Float64Array(4);
const e = new Float64Array(4);

/** How many ticks equalUTicksInto writes: perSegment per segment plus the end, u = 0 … 1. */
export function equalUCount(curve: Curve, perSegment: number): number {
  checkInteger('equalUCount', 'perSegment', perSegment, 1);
  return perSegment * curve.segments + 1;
}

/**
 * Writes, per tick k (u = k/n), two points of `stride` numbers: P(u) and P(u) + T, T the unit
 * direction of travel there (the first two coordinates; extra ones 0), for a mark drawn across the
 * curve. T is P′(u)/|P′(u)|; where the curve stops (P′ = 0, e.g. Catmull-Rom with s = 0 at a knot)
 * it is along P″, the line the curve starts to move on (the sign does not matter for a mark across
 * the curve), and (+1, 0) for a curve that does not move at all. At a joint the right-hand side is taken, at u = 1 the left. Returns the tick count.
 * No allocation.
 */
export function equalUTicksInto(curve: Curve, perSegment: number, out: NumericArray, stride = 3): number {
  const fn = 'equalUTicksInto';
  const count = equalUCount(curve, perSegment);
  checkInteger(fn, 'stride', stride, 2);
  if (out.length < 2 * count * stride)
    throw new RangeError(`${fn}: out needs at least ${2 * count * stride} numbers, got ${out.length}`);
  const n = count - 1;
  for (let k = 0; k <= n; k++) {
    const u = k / n;
    const side: Side = k === n ? 'left' : 'right';
    const at = 2 * k * stride;
    curve.derivativeInto(u, 0, d, side);
    const x = d[0]!;
    const y = curve.dimension > 1 ? d[1]! : 0;
    let [tx, ty] = direction(curve, u, side, 1);
    if (tx === 0 && ty === 0) [tx, ty] = direction(curve, u, side, 2);
    if (tx === 0 && ty === 0) tx = 1;
    for (let i = 0; i < stride; i++) out[at + i] = out[at + stride + i] = 0;
    out[at] = x;
    out[at + 1] = y;
    out[at + stride] = x + tx;
    out[at + stride + 1] = y + ty;
  }
  return count;
}

/** The unit direction of d^order P/du^order in the plane of the first two coordinates, (0, 0) if it vanishes. */
function direction(curve: Curve, u: number, side: Side, order: number): [number, number] {
  curve.derivativeInto(u, order, e, side);
  const x = e[0]!;
  const y = curve.dimension > 1 ? e[1]! : 0;
  const len = Math.hypot(x, y);
  return len > 1e-12 * (1 + Math.abs(x) + Math.abs(y)) && Number.isFinite(len) ? [x / len, y / len] : [0, 0];
}

/**
 * The distances between consecutive equal-u ticks, |P(u_{k+1}) − P(u_k)| (all coordinates): the
 * parametric speed made countable. Equal gaps mean even speed; their ratio max/min is how uneven.
 */
export function equalUGaps(curve: Curve, perSegment: number): number[] {
  const n = equalUCount(curve, perSegment) - 1;
  const gaps: number[] = [];
  let prev = curve.at(0);
  for (let k = 1; k <= n; k++) {
    const q = curve.at(k / n);
    gaps.push(Math.hypot(...q.map((v, i) => v - prev[i]!)));
    prev = q;
  }
  return gaps;
}
