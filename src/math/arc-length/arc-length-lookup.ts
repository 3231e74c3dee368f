import { checkFinite, clamp01 } from '../checks';
import type { ArcLengthTable } from './arc-length';

/** Inverting the arc-length table: binary search for the bracketing rows, then pick or interpolate. */

/** 'nearest' row, 'linear' between rows (the lecture), or 'cubic' Hermite using du/ds = 1/|P′|. */
export type LookupMode = 'nearest' | 'linear' | 'cubic';

/** One step of the binary search: the rows lo < hi that still bracket the target s. */
export interface Bracket {
  readonly lo: number;
  readonly hi: number;
}

function search(table: ArcLengthTable, target: number, steps?: Bracket[]): number {
  const s = table.s;
  let lo = 0;
  let hi = s.length - 1;
  steps?.push({ lo, hi });
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (s[mid]! < target) lo = mid;
    else hi = mid;
    steps?.push({ lo, hi });
  }
  return lo;
}

function clampS(fn: string, table: ArcLengthTable, s: number): number {
  checkFinite(fn, 's', s);
  return s > 0 ? (s < table.length ? s : table.length) : 0;
}

/** The brackets (lo, hi) visited by the binary search for s, first [0, N], last the final pair. */
export function lookupSteps(table: ArcLengthTable, s: number): Bracket[] {
  const steps: Bracket[] = [];
  search(table, clampS('lookupSteps', table, s), steps);
  return steps;
}

/**
 * The u at arc length s (clamped to [0, length]). A zero-length table gives u = 0. Modes: see LookupMode;
 * 'cubic' needs the speeds of preciseArcLengthTable (falls back to 'linear' otherwise).
 */
export function uAtArcLength(table: ArcLengthTable, s: number, mode: LookupMode = 'linear'): number {
  const target = clampS('uAtArcLength', table, s);
  if (!(table.length > 0) || target === 0) return 0;
  if (target === table.length) return table.u[table.u.length - 1]!;
  return interpolate(table, search(table, target), target, mode);
}

/**
 * A fast inverse s -> u for hot loops (moveAlong): the same bracket and result as uAtArcLength, but the
 * search starts from the proportional guess N·s/length and walks (usually 0-2 steps) instead of bisecting.
 */
export function arcLengthInverse(table: ArcLengthTable, mode: LookupMode = 'linear'): (s: number) => number {
  const ss = table.s;
  const L = table.length;
  const last = ss.length - 1;
  const uEnd = table.u[last]!;
  const scale = L > 0 ? last / L : 0;
  return (s: number) => {
    if (!(s > 0) || !(L > 0)) return 0;
    if (s >= L) return uEnd;
    let lo = Math.floor(s * scale);
    if (lo >= last) lo = last - 1;
    while (lo > 0 && !(ss[lo]! < s)) lo--;
    while (lo < last - 1 && ss[lo + 1]! < s) lo++;
    return interpolate(table, lo, s, mode);
  };
}

/**
 * The slope du/ds of arcLengthInverse(table, mode) at s, exact (no difference quotient): the table's
 * own error shows, not an estimator's. 'linear': Δu/Δs of the row, constant within it and jumping at
 * every row; `side` picks the row at a row boundary ('left': the row ending at s). 'cubic': the
 * Hermite's derivative (0 where it is clamped). 'nearest' is a staircase: 0. s is clamped to
 * [0, length]; a zero-length table gives 0.
 */
export function arcLengthInverseSlope(
  table: ArcLengthTable,
  mode: LookupMode = 'linear',
): (s: number, side?: 'left' | 'right') => number {
  const ss = table.s;
  const L = table.length;
  const last = ss.length - 1;
  const scale = L > 0 ? last / L : 0;
  return (s: number, side: 'left' | 'right' = 'right') => {
    if (!(L > 0) || mode === 'nearest') return 0;
    const x = s > 0 ? (s < L ? s : L) : 0;
    let lo = Math.min(last - 1, Math.floor(x * scale));
    // 'right': s[lo] <= x < s[lo + 1]; 'left': s[lo] < x <= s[lo + 1] (the ends take the end rows)
    if (side === 'right') {
      while (lo > 0 && ss[lo]! > x) lo--;
      while (lo < last - 1 && ss[lo + 1]! <= x) lo++;
    } else {
      while (lo > 0 && !(ss[lo]! < x)) lo--;
      while (lo < last - 1 && ss[lo + 1]! < x) lo++;
    }
    return slope(table, lo, x, mode);
  };
}

function slope(table: ArcLengthTable, lo: number, target: number, mode: LookupMode): number {
  const { u, s: ss } = table;
  const h = ss[lo + 1]! - ss[lo]!;
  const du = u[lo + 1]! - u[lo]!;
  if (!(h > 0)) return 0;
  const left = table.speedLeft;
  const right = table.speedRight;
  if (mode === 'linear' || !left || !right) return du / h;
  // the derivative of interpolate's cubic, in s: the same slopes and limit
  const x = (target - ss[lo]!) / h;
  const cap = (3 * du) / h;
  const v0 = right[lo]!;
  const v1 = left[lo + 1]!;
  const m0 = (v0 > 0 && 1 / v0 < cap ? 1 / v0 : cap) * h;
  const m1 = (v1 > 0 && 1 / v1 < cap ? 1 / v1 : cap) * h;
  const raw = (x * x * x - 2 * x * x + x) * m0 + (-2 * x * x * x + 3 * x * x) * du + (x * x * x - x * x) * m1;
  if (raw < 0 || raw > du) return 0; // interpolate clamps it there: flat
  const dr = (3 * x * x - 4 * x + 1) * m0 + (-6 * x * x + 6 * x) * du + (3 * x * x - 2 * x) * m1;
  return dr / h;
}

/** u between rows lo and lo + 1 for a target with s[lo] < target <= s[lo + 1]. */
function interpolate(table: ArcLengthTable, lo: number, target: number, mode: LookupMode): number {
  const { u, s: ss } = table;
  const s0 = ss[lo]!;
  const s1 = ss[lo + 1]!;
  const h = s1 - s0;
  const u0 = u[lo]!;
  const u1 = u[lo + 1]!;
  const du = u1 - u0;
  if (mode === 'nearest') return target - s0 <= s1 - target ? u0 : u1;
  if (!(h > 0)) return u0;
  const x = (target - s0) / h;
  const left = table.speedLeft;
  const right = table.speedRight;
  if (mode === 'linear' || !left || !right) return u0 + x * du;
  // cubic Hermite in s with slopes du/ds = 1/speed, limited to 3 × the secant (monotone, finite at cusps)
  const cap = (3 * du) / h;
  const v0 = right[lo]!;
  const v1 = left[lo + 1]!;
  const m0 = (v0 > 0 && 1 / v0 < cap ? 1 / v0 : cap) * h;
  const m1 = (v1 > 0 && 1 / v1 < cap ? 1 / v1 : cap) * h;
  const x2 = x * x;
  const x3 = x2 * x;
  const r = u0 + (x3 - 2 * x2 + x) * m0 + (-2 * x3 + 3 * x2) * du + (x3 - x2) * m1;
  return r < u0 ? u0 : r > u1 ? u1 : r;
}

/** Arc length at parameter u from the table (linear between rows; u clamped to [0, 1]). */
export function arcLengthAt(table: ArcLengthTable, u: number): number {
  const x = clamp01(checkFinite('arcLengthAt', 'u', u));
  const us = table.u;
  const last = us.length - 1;
  if (x >= us[last]!) return table.length;
  let lo = 0;
  let hi = last;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (us[mid]! <= x) lo = mid;
    else hi = mid;
  }
  const t = (x - us[lo]!) / (us[lo + 1]! - us[lo]!);
  return table.s[lo]! + t * (table.s[lo + 1]! - table.s[lo]!);
}
