import { checkFinite, clamp01 } from '../checks';
import { gaussLegendre } from '../gauss';
import type { Curve } from '../types';

/** Continuity, curvature and bending energy: the lecture's vocabulary for "smooth". */

const norm = (v: readonly number[]): number => Math.hypot(...v);
const dot = (a: readonly number[], b: readonly number[]): number => a.reduce((s, x, i) => s + x * b[i]!, 0);

/** What continuityAt found at one parameter value. */
export interface Continuity {
  readonly u: number;
  /** |right − left| of position, first and second derivative (global u). */
  readonly jumps: readonly [number, number, number];
  /** Highest k in {0, 1, 2} with C^k continuity here, −1 if even the position jumps. */
  readonly k: -1 | 0 | 1 | 2;
  /** Tangent directions agree (collinear, same sense), the lecture's condition on Bézier controls. */
  readonly g1: boolean;
  /** One-sided limits [position, P′, P″]. */
  readonly left: readonly number[][];
  readonly right: readonly number[][];
}

/**
 * Exact one-sided limits at u (segment polynomials, no finite differences) and the highest order that
 * is continuous: a jump counts as zero if it is below tolerance × max(|left|, |right|, 1e-300) for that
 * order, or below tolerance × the position's size (so second derivatives that are 0 ± rounding pass).
 */
export function continuityAt(curve: Curve, u: number, tolerance = 1e-9): Continuity {
  const uc = clamp01(checkFinite('continuityAt', 'u', u));
  const left = [0, 1, 2].map((o) => curve.derivativeSided(uc, o, 'left'));
  const right = [0, 1, 2].map((o) => curve.derivativeSided(uc, o, 'right'));
  const jumps = [0, 1, 2].map((o) => norm(right[o]!.map((x, d) => x - left[o]![d]!))) as [
    number,
    number,
    number,
  ];
  const size = Math.max(norm(left[0]!), norm(right[0]!), 1);
  let k: -1 | 0 | 1 | 2 = -1;
  for (let o = 0; o < 3; o++) {
    const scale = Math.max(norm(left[o]!), norm(right[o]!), size);
    if (jumps[o]! > tolerance * scale) break;
    k = o as 0 | 1 | 2;
  }
  const l1 = norm(left[1]!);
  const r1 = norm(right[1]!);
  let g1: boolean;
  if (k >= 1) g1 = true;
  else if (k < 0 || l1 === 0 || r1 === 0) g1 = false;
  else g1 = dot(left[1]!, right[1]!) / (l1 * r1) >= 1 - tolerance;
  return { u: uc, jumps, k, g1, left, right };
}

/**
 * Curvature in any dimension: sqrt(|P′|²|P″|² − (P′·P″)²) / |P′|³. Returns 0 where the speed is 0
 * (the curvature is undefined there; 0 keeps plots finite).
 */
export function curvature(curve: Curve, u: number): number {
  const d1 = curve.derivative(u, 1);
  const d2 = curve.derivative(u, 2);
  const a = dot(d1, d1);
  if (!(a > 0)) return 0;
  const num = Math.max(0, a * dot(d2, d2) - dot(d1, d2) ** 2);
  const k = Math.sqrt(num) / (a * Math.sqrt(a));
  return Number.isFinite(k) ? k : 0;
}

/**
 * Bending energy ∫_0^1 |P″(u)|² du, Gauss–Legendre per segment with enough nodes to be exact for the
 * curve's degree (|P″|² has degree 2(degree − 2)): exact up to rounding for cubics and Lagrange curves.
 */
export function bendingEnergy(curve: Curve): number {
  const n = curve.segments;
  const k = Math.max(2, curve.degree);
  let total = 0;
  for (let i = 0; i < n; i++) {
    const a = i / n;
    const b = (i + 1) / n;
    total += gaussLegendre(
      (u) => {
        const d2 = curve.derivativeSided(u, 2, 'right');
        return dot(d2, d2);
      },
      a,
      b,
      k,
    );
  }
  return total;
}
