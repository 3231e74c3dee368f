import { checkInteger, checkPoint, checkPoints } from '../checks';
import type { Point } from '../types';

/**
 * Continuity at the joint p4 between two cubic Bézier segments p1..p4 and p4..p7 of one bezierSpline
 * (both segments span the same length of u, so equal local derivatives are equal global ones).
 * P′ at the joint: 3(p4 − p3) from the left, 3(p5 − p4) from the right; P″: 6(p2 − 2p3 + p4) and
 * 6(p4 − 2p5 + p6).
 */

/** How the neighbours of a joint follow a drag: unconstrained, G1 (collinear) or C1 (mirrored). */
export type JointMode = 'free' | 'collinear' | 'mirrored';

/** Below this distance from the joint a neighbour has no direction to follow (world units). */
const DIRECTIONLESS = 1e-9;

/** Throws unless every named point is finite and has the dimension of the first. */
function checkSameDimension(fn: string, named: Record<string, Point>): void {
  const entries = Object.entries(named);
  const [first, p] = entries[0]!;
  const dim = checkPoints(fn, first, [p], 1)[0]!.length;
  for (const [name, q] of entries) checkPoint(fn, name, q, dim);
}

/** C1: p5 = 2p4 − p3, the two legs at p4 equal and opposite. */
export function c1Partner(p3: Point, p4: Point): number[] {
  checkSameDimension('c1Partner', { p3, p4 });
  return p4.map((x, d) => 2 * x - p3[d]!);
}

/** G1: p5 turned onto the ray from p3 through p4, keeping |p5 − p4|. With p3 on p4 there is no ray: p5 stays. */
export function g1Partner(p3: Point, p4: Point, p5: Point): number[] {
  checkSameDimension('g1Partner', { p3, p4, p5 });
  const away = p4.map((x, d) => x - p3[d]!);
  const len = Math.hypot(...away);
  if (!(len > DIRECTIONLESS)) return p5.slice();
  const keep = Math.hypot(...p5.map((x, d) => x - p4[d]!));
  return p4.map((x, d) => x + (away[d]! / len) * keep);
}

/**
 * C2: equal P′ fixes p5 = 2p4 − p3; equal P″, p4 − 2p5 + p6 = p2 − 2p3 + p4, then fixes
 * p6 = 2p5 − 2p3 + p2 = p2 + 4(p4 − p3). (Only p7 is left free: C2 cubics have one free point each.)
 */
export function c2Targets(p2: Point, p3: Point, p4: Point): { p5: number[]; p6: number[] } {
  checkSameDimension('c2Targets', { p2, p3, p4 });
  return { p5: c1Partner(p3, p4), p6: p2.map((x, d) => x + 4 * (p4[d]! - p3[d]!)) };
}

/**
 * The controls (3n + 1, as bezierSpline) after control `moved` went to its new place, with the joint
 * rule applied at interior joints (indices 3, 6, …): moving a joint with `previous` (its place before)
 * carries both neighbours along, in every mode; moving a neighbour turns its partner through the joint
 * onto the same line ('collinear' keeps the partner's distance, 'mirrored' copies the mover's). A
 * neighbour on top of its joint has no direction, so the partner stays. End points are not joints.
 */
export function enforceJoint(
  points: readonly Point[],
  moved: number,
  mode: JointMode,
  previous?: Point,
): number[][] {
  const fn = 'enforceJoint';
  checkPoints(fn, 'points', points, 4);
  if ((points.length - 1) % 3 !== 0) throw new RangeError(`${fn}: needs 3n + 1 points, got ${points.length}`);
  checkInteger(fn, 'moved', moved, 0);
  if (moved >= points.length)
    throw new RangeError(`${fn}: moved must be an index below ${points.length}, got ${moved}`);
  if (mode !== 'free' && mode !== 'collinear' && mode !== 'mirrored') {
    throw new TypeError(`${fn}: mode must be 'free', 'collinear' or 'mirrored', got ${String(mode)}`);
  }
  const q = points.map((p) => p.slice());
  const last = points.length - 1;
  const interior = (j: number): boolean => j > 0 && j < last;
  if (moved % 3 === 0) {
    if (!previous || !interior(moved)) return q;
    const delta = checkPoint(fn, 'previous', previous, q[0]!.length).map((x, d) => q[moved]![d]! - x);
    for (const i of [moved - 1, moved + 1]) q[i] = q[i]!.map((x, d) => x + delta[d]!);
    return q;
  }
  const joint = moved % 3 === 2 ? moved + 1 : moved - 1;
  if (mode === 'free' || !interior(joint)) return q;
  const partner = 2 * joint - moved;
  const mover = q[moved]!;
  const centre = q[joint]!;
  if (!(Math.hypot(...centre.map((x, d) => x - mover[d]!)) > DIRECTIONLESS)) return q;
  q[partner] = mode === 'mirrored' ? c1Partner(mover, centre) : g1Partner(mover, centre, q[partner]!);
  return q;
}
