import { checkFinite, checkInteger } from '../checks';
import type { SpeedProfile } from '../easing/easing';

/**
 * A speed profile as a CSS easing: distance(t) is exactly what CSS calls the output progress at
 * input progress t, so an element animated with the easing covers the profile's distance.
 */

/** A CSS `linear()` easing and how well it follows the profile. */
export interface CssLinear {
  readonly css: string;
  /** Number of stops (points of the piecewise-linear easing). */
  readonly stops: number;
  /** Largest |easing(t) − distance(t)| at 2001 equally spaced t, rounding of the printed stops included. */
  readonly maxError: number;
}

const DENSE = 2000;
const round = (x: number, digits: number): number => Number(x.toFixed(digits));
/** A number as CSS wants it: no exponent, no trailing zeros, no "-0". */
const num = (x: number, digits: number): string => String(round(x, digits) + 0);

/** Largest distance between a piecewise-linear function through stops (t, v) and f, at DENSE + 1 t. */
function maxDeviation(ts: readonly number[], vs: readonly number[], f: (t: number) => number): number {
  let worst = 0;
  let k = 0;
  for (let i = 0; i <= DENSE; i++) {
    const t = i / DENSE;
    while (k < ts.length - 2 && t > ts[k + 1]!) k++;
    const w = ts[k + 1]! > ts[k]! ? (t - ts[k]!) / (ts[k + 1]! - ts[k]!) : 0;
    worst = Math.max(worst, Math.abs(vs[k]! + w * (vs[k + 1]! - vs[k]!) - f(t)));
  }
  return worst;
}

/**
 * The profile as `linear(...)` with few stops, by a greedy pass: from each stop the next is the
 * farthest t on a 1/2000 grid (doubling, then bisection) whose chord stays within `tolerance`/2 of
 * distance(t) in between; stops
 * are printed to 5 decimals (so rounding adds at most 1e-5). Checked at 2001 t: maxError ≤ tolerance.
 */
export function cssLinear(profile: SpeedProfile, tolerance = 1e-3): CssLinear {
  const fn = 'cssLinear';
  if (!(checkFinite(fn, 'tolerance', tolerance) > 1e-5))
    throw new RangeError(`${fn}: tolerance must be > 1e-5, got ${tolerance}`);
  const f = (t: number): number => profile.distance(t);
  const grid = (i: number): number => i / DENSE;
  const chordOk = (a: number, b: number): boolean => {
    const [ta, tb] = [grid(a), grid(b)];
    const [fa, fb] = [f(ta), f(tb)];
    for (let i = a + 1; i < b; i++) {
      const t = grid(i);
      if (Math.abs(fa + ((t - ta) / (tb - ta)) * (fb - fa) - f(t)) > tolerance / 2) return false;
    }
    return true;
  };
  const idx = [0];
  while (idx[idx.length - 1]! < DENSE) {
    const a = idx[idx.length - 1]!;
    // doubling to the first chord that fails, then bisection between the last that fits and it
    let b = a + 1;
    let step = 2;
    while (a + step <= DENSE && chordOk(a, a + step)) [b, step] = [a + step, step * 2];
    let hi = Math.min(DENSE + 1, a + step);
    if (b === DENSE) hi = b;
    while (hi - b > 1) {
      const mid = (b + hi) >> 1;
      if (chordOk(a, mid)) b = mid;
      else hi = mid;
    }
    idx.push(b);
  }
  const ts = idx.map((i) => round(grid(i), 5));
  const vs = idx.map((i) => round(f(grid(i)), 5));
  const parts = ts.map((t, i) =>
    i === 0 || i === ts.length - 1 ? num(vs[i]!, 5) : `${num(vs[i]!, 5)} ${num(100 * t, 3)}%`,
  );
  return { css: `linear(${parts.join(', ')})`, stops: ts.length, maxError: maxDeviation(ts, vs, f) };
}

/** The CSS cubic-bezier(x1, y1, x2, y2) timing function at input progress x (x1, x2 in [0, 1]). */
export function cubicBezierAt(x1: number, y1: number, x2: number, y2: number, x: number): number {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  const bez = (a: number, b: number, s: number): number =>
    3 * a * s * (1 - s) ** 2 + 3 * b * s * s * (1 - s) + s ** 3;
  const slope = (a: number, b: number, s: number): number =>
    3 * a * (1 - s) * (1 - 3 * s) + 3 * b * s * (2 - 3 * s) + 3 * s * s;
  // x(s) is monotone for x1, x2 in [0, 1]: Newton from s = x inside a shrinking bracket (bisection
  // where Newton would leave it or stall), to 1e-12
  let lo = 0;
  let hi = 1;
  let s = x;
  for (let k = 0; k < 50; k++) {
    const e = bez(x1, x2, s) - x;
    if (Math.abs(e) < 1e-12) break;
    if (e < 0) lo = s;
    else hi = s;
    const d = slope(x1, x2, s);
    const next = d > 1e-12 ? s - e / d : NaN;
    s = next > lo && next < hi ? next : (lo + hi) / 2;
  }
  return bez(y1, y2, s);
}

/** A `cubic-bezier()` fitted to a profile, with its largest error. */
export interface CubicBezierFit {
  readonly css: string;
  readonly controls: readonly [number, number, number, number];
  /** Largest |cubic-bezier(t) − distance(t)| at 1001 equally spaced t. */
  readonly maxError: number;
}

/**
 * The cubic-bezier() closest to the profile in the largest error at 101 t: a Nelder–Mead search over
 * (x1, y1, x2, y2) with x1, x2 clamped to [0, 1] (CSS's rule), from the symmetric ease, restarted
 * twice; printed to 4 decimals; the error stated is measured at 1001 t.
 */
export function cubicBezierFit(profile: SpeedProfile, samples = 100): CubicBezierFit {
  checkInteger('cubicBezierFit', 'samples', samples, 10);
  const ts = Array.from({ length: samples + 1 }, (_, i) => i / samples);
  const target = ts.map((t) => profile.distance(t));
  const clampX = (v: readonly number[]): [number, number, number, number] => [
    Math.min(1, Math.max(0, v[0]!)),
    v[1]!,
    Math.min(1, Math.max(0, v[2]!)),
    v[3]!,
  ];
  const cost = (v: readonly number[]): number => {
    const [a, b, c, d] = clampX(v);
    let worst = 0;
    for (let i = 0; i <= samples; i++)
      worst = Math.max(worst, Math.abs(cubicBezierAt(a, b, c, d, ts[i]!) - target[i]!));
    return worst;
  };
  let best: number[] = [0.42, 0, 0.58, 1];
  for (let restart = 0; restart < 2; restart++) best = nelderMead(cost, best, 0.15 / (restart + 1), 250);
  const controls = clampX(best).map((x) => round(x, 4)) as unknown as [number, number, number, number];
  let maxError = 0;
  for (let i = 0; i <= 1000; i++)
    maxError = Math.max(
      maxError,
      Math.abs(cubicBezierAt(...controls, i / 1000) - profile.distance(i / 1000)),
    );
  return { css: `cubic-bezier(${controls.map((x) => num(x, 4)).join(', ')})`, controls, maxError };
}

/** Nelder–Mead minimisation of f from x0 with an initial simplex of size `scale`. */
function nelderMead(
  f: (x: readonly number[]) => number,
  x0: readonly number[],
  scale: number,
  iterations: number,
): number[] {
  const n = x0.length;
  let simplex = [x0.slice(), ...x0.map((_, i) => x0.map((x, j) => (i === j ? x + scale : x)))].map((x) => ({
    x,
    v: f(x),
  }));
  for (let it = 0; it < iterations; it++) {
    simplex.sort((a, b) => a.v - b.v);
    const c = Array.from({ length: n }, (_, d) => simplex.slice(0, n).reduce((s, p) => s + p.x[d]!, 0) / n);
    const worst = simplex[n]!;
    const at = (k: number): number[] => c.map((cd, d) => cd + k * (worst.x[d]! - cd));
    const r = { x: at(-1), v: 0 };
    r.v = f(r.x);
    if (r.v < simplex[0]!.v) {
      const e = { x: at(-2), v: 0 };
      e.v = f(e.x);
      simplex[n] = e.v < r.v ? e : r;
    } else if (r.v < simplex[n - 1]!.v) simplex[n] = r;
    else {
      const k = { x: at(0.5), v: 0 };
      k.v = f(k.x);
      if (k.v < worst.v) simplex[n] = k;
      else {
        const b = simplex[0]!.x;
        simplex = simplex
          .map((p, i) => (i === 0 ? p : { x: p.x.map((x, d) => b[d]! + 0.5 * (x - b[d]!)), v: 0 }))
          .map((p, i) => (i === 0 ? p : { x: p.x, v: f(p.x) }));
      }
    }
  }
  simplex.sort((a, b) => a.v - b.v);
  return simplex[0]!.x;
}
