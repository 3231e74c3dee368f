import { arcLengthTable, preciseArcLengthTable } from '../arc-length/arc-length';
import type { ArcLengthTable } from '../arc-length/arc-length';
import { arcLengthInverse, arcLengthInverseSlope } from '../arc-length/arc-length-lookup';
import { checkInteger } from '../checks';
import type { SpeedProfile } from './easing';
import type { Curve, NumericArray } from '../types';

/** Motion along a path: the lecture's pipeline t → s = distance(t)·L → u(s) → P(u). */

/** Every stage of the pipeline for one time t, for plotting. */
export interface MotionStages {
  readonly t: number;
  readonly s: number;
  readonly u: number;
  readonly point: number[];
}

/** A motion: call it with t to get the point; the stages and the table are exposed for slides. */
export interface Motion {
  (t: number): number[];
  readonly table: ArcLengthTable;
  /** Total arc length L as the table measures it. */
  readonly length: number;
  readonly method: 'table' | 'precise';
  /** The curve parameter u at time t. */
  uAt(t: number): number;
  /** The arc length s = distance(t)·L travelled by time t (the pipeline's second stage). */
  sAt(t: number): number;
  stages(t: number): MotionStages;
  /** Writes the point at time t into out (no allocation). */
  atInto<T extends NumericArray>(t: number, out: T, offset?: number): T;
  /**
   * The speed |dP/dt| at t, exact: |P′(u)| · du/ds · ds/dt with the lookup's own du/ds (a linear
   * lookup's jumps at every row; `side` picks the row at a boundary). No difference quotient.
   */
  speedAt(t: number, side?: 'left' | 'right'): number;
}

/** Options of moveAlong: table rows (intervals) and the inversion method. */
export interface MoveAlongOptions {
  readonly samples?: number;
  /**
   * 'table': the lecture's chord-sum table at u = i/N with linear lookup (positions 2nd order, spacing
   * only 1st order). 'precise': rows on segment joints, Gauss–Legendre lengths, cubic Hermite u(s) with
   * du/ds = 1/|P′|: spacing errors orders of magnitude smaller at the same cost per lookup.
   */
  readonly method?: 'table' | 'precise';
}

/** Moves along `curve` with the speed `profile`; the table is built once here (rebuild when points move). */
export function moveAlong(curve: Curve, profile: SpeedProfile, options: MoveAlongOptions = {}): Motion {
  const samples = checkInteger('moveAlong', 'options.samples', options.samples ?? 200, 1);
  const method = options.method ?? 'table';
  if (method !== 'table' && method !== 'precise') {
    throw new RangeError(`moveAlong: options.method must be 'table' or 'precise', got ${String(method)}`);
  }
  const table = method === 'table' ? arcLengthTable(curve, samples) : preciseArcLengthTable(curve, samples);
  const mode = method === 'table' ? 'linear' : 'cubic';
  const L = table.length;
  const sAt = (t: number): number => profile.distance(t) * L;
  const inverse = arcLengthInverse(table, mode);
  const uAt = (t: number): number => {
    const d = profile.distance(t);
    return d === 1 ? 1 : inverse(d * L);
  };
  const slope = arcLengthInverseSlope(table, mode);
  const tangent = new Float64Array(curve.dimension);
  const speedAt = (t: number, side: 'left' | 'right' = 'right'): number => {
    const u = uAt(t);
    curve.derivativeInto(u, 1, tangent, side);
    let d = 0;
    for (let i = 0; i < tangent.length; i++) d += tangent[i]! * tangent[i]!;
    return Math.sqrt(d) * slope(profile.distance(t) * L, side) * profile.velocity(t) * L;
  };
  const motion = ((t: number) => curve.at(uAt(t))) as Motion;
  // a function's own `length` is read-only but configurable: redefine it as the arc length
  Object.defineProperty(motion, 'length', { value: L, enumerable: true });
  return Object.assign(motion, {
    table,
    method,
    uAt,
    sAt,
    speedAt,
    stages(t: number): MotionStages {
      const u = uAt(t);
      return { t, s: sAt(t), u, point: curve.at(u) };
    },
    atInto<T extends NumericArray>(t: number, out: T, offset = 0): T {
      return curve.atInto(uAt(t), out, offset);
    },
  });
}
