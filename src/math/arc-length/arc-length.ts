import { checkFinite, checkInteger, clamp01 } from '../checks';
import { evaluator } from '../curves/curve-like';
import type { Evaluator } from '../curves/curve-like';
import { gaussLegendre } from '../gauss';
import type { CurveLike } from '../types';

/** Arc length: the lecture's table of chord sums, its inverse, and a precise reference. */

/** Rows (u_i, s_i), i = 0..N, s increasing from 0 to length; optional one-sided speeds per row. */
export interface ArcLengthTable {
  readonly u: Float64Array;
  readonly s: Float64Array;
  readonly length: number;
  /** |P′| at each row from the left / right (only in preciseArcLengthTable; they differ at kinks). */
  readonly speedLeft?: Float64Array;
  readonly speedRight?: Float64Array;
}

/**
 * Gauss–Legendre nodes per table interval of preciseArcLengthTable: 4 nodes are exact to degree 7,
 * and on intervals of 1/200 of a smooth segment the error (about h^9) is far below rounding.
 */
const PRECISE_TABLE_NODES = 4;

/** The lecture's method: sample u_i = i/N (N intervals, N + 1 rows) and accumulate chord lengths. */
export function arcLengthTable(curve: CurveLike, samples: number): ArcLengthTable {
  checkInteger('arcLengthTable', 'samples', samples, 1);
  const ev = evaluator('arcLengthTable', curve);
  const n = samples;
  const u = new Float64Array(n + 1);
  const s = new Float64Array(n + 1);
  const dim = ev.dimension;
  let prev: Float64Array = ev.point(0, new Float64Array(dim));
  let next: Float64Array = new Float64Array(dim);
  let sum = 0;
  for (let i = 1; i <= n; i++) {
    const ui = i / n;
    ev.point(ui, next);
    let d2 = 0;
    for (let d = 0; d < dim; d++) {
      const e = next[d]! - prev[d]!;
      d2 += e * e;
    }
    sum += Math.sqrt(d2);
    u[i] = ui;
    s[i] = sum;
    [prev, next] = [next, prev];
  }
  return { u, s, length: sum };
}

/**
 * A table for accurate inversion: rows on every segment joint (N rounded up to a multiple of the
 * segment count, where the speed has a kink), s by 4-point Gauss–Legendre on |P′| per interval (not
 * chords), and one-sided speeds for the cubic Hermite inverse uAtArcLength(table, s, 'cubic').
 */
export function preciseArcLengthTable(curve: CurveLike, samples: number): ArcLengthTable {
  checkInteger('preciseArcLengthTable', 'samples', samples, 1);
  const ev = evaluator('preciseArcLengthTable', curve);
  const n = Math.ceil(samples / ev.segments) * ev.segments;
  const u = new Float64Array(n + 1);
  const s = new Float64Array(n + 1);
  const speedLeft = new Float64Array(n + 1);
  const speedRight = new Float64Array(n + 1);
  const speed = (x: number): number => ev.speed(x, 'right');
  const perSegment = n / ev.segments;
  speedRight[0] = ev.speed(0, 'right');
  speedLeft[0] = speedRight[0]!;
  let sum = 0;
  for (let i = 1; i <= n; i++) {
    const ui = i / n;
    sum += gaussLegendre(speed, (i - 1) / n, ui, PRECISE_TABLE_NODES);
    u[i] = ui;
    s[i] = sum;
    speedLeft[i] = ev.speed(ui, 'left');
    // the one-sided speeds differ only at joints
    speedRight[i] = i === n || i % perSegment !== 0 ? speedLeft[i]! : ev.speed(ui, 'right');
  }
  return { u, s, length: sum, speedLeft, speedRight };
}

/** Bisection depth limit of the adaptive quadrature (kinks of |P′| at zero speed need ~20 levels). */
const MAX_DEPTH = 24;
/** Speed evaluations of one adaptive step: 8-point Gauss–Legendre on each half. */
const STEP_COST = 16;

/** What stops the bisection besides the tolerance: the integrand's own accuracy and a budget. */
interface Limits {
  /** Absolute speed noise: a difference below 2·noise·width is rounding, not quadrature error. */
  readonly noise: number;
  /** No half narrower than this. */
  readonly resolution: number;
  /** Speed evaluations left (shared by all pieces). */
  budget: number;
}

function adaptive(
  ev: Evaluator,
  a: number,
  b: number,
  whole: number,
  tol: number,
  depth: number,
  lim: Limits,
): number {
  const f = (x: number): number => ev.speed(x, 'right');
  const m = (a + b) / 2;
  const l = gaussLegendre(f, a, m, 8);
  const r = gaussLegendre(f, m, b, 8);
  lim.budget -= STEP_COST;
  const floor = Math.max(tol, 1e-15 * (l + r), 2 * lim.noise * (b - a));
  const last = depth >= MAX_DEPTH || m - a < 2 * lim.resolution || lim.budget < 2 * STEP_COST;
  if (last || Math.abs(l + r - whole) <= floor) return l + r;
  return adaptive(ev, a, m, l, tol / 2, depth + 1, lim) + adaptive(ev, m, b, r, tol / 2, depth + 1, lim);
}

/**
 * Precise arc length between u0 and u1 (clamped; negative if u1 < u0): adaptive 8-point Gauss–Legendre
 * on |P′(u)|, split at the segment joints, to about 1e-12 relative for a Curve. A plain function's
 * finite differences carry rounding noise (about 1e-12 of its coordinates' size per speed value): the
 * bisection stops where only that noise is left, never goes below the difference step, and spends at
 * most about 16 000 function calls: smooth functions come out to 1e-10 relative or better (what the
 * finite differences themselves allow; coordinates far from the origin scale the noise up).
 */
export function arcLength(curve: CurveLike, u0 = 0, u1 = 1): number {
  const ev = evaluator('arcLength', curve);
  let a = clamp01(checkFinite('arcLength', 'u0', u0));
  let b = clamp01(checkFinite('arcLength', 'u1', u1));
  const sign = b < a ? -1 : 1;
  if (b < a) [a, b] = [b, a];
  if (a === b) return 0;
  const n = ev.segments;
  const cuts = [a];
  for (let i = Math.floor(a * n) + 1; i < n && i / n < b; i++) cuts.push(i / n);
  cuts.push(b);
  const f = (x: number): number => ev.speed(x, 'right');
  const pieces = cuts.slice(1).map((x, i) => gaussLegendre(f, cuts[i]!, x, 8));
  const estimate = pieces.reduce((p, q) => p + q, 0);
  const tol = 1e-14 * Math.max(estimate, 1e-300);
  // asked after the first estimate, so the noise reflects the size of the points seen
  const { noise, resolution, budget } = ev.accuracy();
  const lim: Limits = { noise, resolution, budget: budget - 8 * pieces.length };
  let total = 0;
  pieces.forEach((w, i) => {
    total += adaptive(ev, cuts[i]!, cuts[i + 1]!, w, tol / pieces.length, 0, lim);
  });
  return sign * total;
}
