import { arcLengthTable, preciseArcLengthTable } from './arc-length';
import { arcLengthInverse } from './arc-length-lookup';
import { checkInteger } from '../checks';
import { gaussLegendre } from '../gauss';
import { newtonArcLengthInverse } from './newton-inverse';
import type { Curve } from '../types';

/**
 * The table's error where it is felt, in position: with s = t (constant speed), how far the point a
 * table of N rows gives lies from the point the exact inversion gives, for many N at once.
 */

/** Rows of the precise table under exactArcLength: intervals of 1/200 of a segment and less. */
const EXACT_ROWS = 200;

/**
 * arclength(0, u) to rounding, cheaply: a precise table (Gauss–Legendre per row) once, then for each u
 * the row below it plus 4-point Gauss–Legendre over the rest of its row (the precise table's own rule).
 */
export function exactArcLength(curve: Curve): { length: number; to: (u: number) => number } {
  const table = preciseArcLengthTable(curve, EXACT_ROWS);
  const n = table.u.length - 1;
  const d = new Float64Array(curve.dimension);
  const speed = (x: number): number => {
    curve.derivativeInto(x, 1, d, 'right');
    let q = 0;
    for (let i = 0; i < d.length; i++) q += d[i]! * d[i]!;
    return Math.sqrt(q);
  };
  const to = (u: number): number => {
    if (!(u > 0)) return 0;
    if (u >= 1) return table.length;
    const i = Math.min(n - 1, Math.floor(u * n));
    const u0 = table.u[i]!;
    return table.s[i]! + (u > u0 ? gaussLegendre(speed, u0, u, 4) : 0);
  };
  return { length: table.length, to };
}

/** Position errors against N: per N, the largest over the times of the distance to the exact point. */
export interface PositionErrors {
  readonly n: readonly number[];
  /** The lecture's table (chords at u = i/N) with linear lookup of s = t·L_N. */
  readonly linear: readonly number[];
  /** One Newton–Raphson step (Parent) from the linear lookup's u, on arclength(0, u) = t·L. */
  readonly newton: readonly number[];
}

/**
 * For each N in `ns`: the largest |P(u_N(t)) − P(u*(t))| over `times` + 1 equal times t, where u* is
 * the exact inverse (Newton–Raphson to convergence on exactArcLength, s = t·L) and u_N the lookup with N
 * rows, or that lookup improved by one Newton step. A zero-length curve has error 0 everywhere.
 */
export function positionErrors(curve: Curve, ns: readonly number[], times = 100): PositionErrors {
  checkInteger('positionErrors', 'times', times, 1);
  ns.forEach((n, i) => checkInteger('positionErrors', `ns[${i}]`, n, 1));
  const exact = exactArcLength(curve);
  const L = exact.length;
  const dim = curve.dimension;
  const ts = Array.from({ length: times + 1 }, (_, k) => k / times);
  const truth = ts.map((t) =>
    curve.at(L > 0 ? newtonArcLengthInverse(curve, t * L, { length: L, arcLengthTo: exact.to }).u : 0),
  );
  const p = new Float64Array(dim);
  const gap = (u: number, k: number): number => {
    curve.atInto(u, p);
    let d = 0;
    for (let i = 0; i < dim; i++) d += (p[i]! - truth[k]![i]!) ** 2;
    return Math.sqrt(d);
  };
  const linear: number[] = [];
  const newton: number[] = [];
  for (const n of ns) {
    const table = arcLengthTable(curve, n);
    const inverse = arcLengthInverse(table, 'linear');
    let worstL = 0;
    let worstN = 0;
    ts.forEach((t, k) => {
      const uL = t === 1 ? 1 : inverse(t * table.length);
      worstL = Math.max(worstL, gap(uL, k));
      if (L > 0) {
        const step = newtonArcLengthInverse(curve, t * L, {
          length: L,
          arcLengthTo: exact.to,
          start: uL,
          maxIterations: 1,
        });
        worstN = Math.max(worstN, gap(step.u, k));
      }
    });
    linear.push(worstL);
    newton.push(worstN);
  }
  return { n: [...ns], linear, newton };
}
