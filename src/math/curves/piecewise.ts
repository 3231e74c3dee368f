import { clamp01 } from '../checks';
import type { Curve, NumericArray, Point, SegmentLocation, Side } from '../types';

/**
 * The engine behind every composite cubic: n segments stored in power form Uᵀ [a, b, c, d],
 * evaluated by Horner without allocation. Segment i covers global u in [i/n, (i+1)/n].
 */
export interface PiecewiseCubic extends Curve {
  /** The n + 1 points the curve passes through at u = i/n, returned bit for bit there. */
  readonly knots: readonly Point[];
  /** Power-basis coefficients: coefficients[(4 i + k) dim + d] for k = 0..3 (u³, u², u, 1). */
  readonly coefficients: Float64Array;
  /** Hermite geometry [P(0), P(1), P'(0), P'(1)] of segment i, tangents in local u (as on the slides). */
  hermiteGeometry(i: number): [number[], number[], number[], number[]];
}

/** Builds a PiecewiseCubic from per-segment coefficient rows [a, b, c, d] (each a point). */
export function piecewiseCubic(
  knots: readonly Point[],
  segmentCoefficients: readonly (readonly Point[])[],
  degree: number,
): PiecewiseCubic {
  const n = segmentCoefficients.length;
  const dim = knots[0]!.length;
  const coef = new Float64Array(n * 4 * dim);
  segmentCoefficients.forEach((rows, i) => {
    for (let k = 0; k < 4; k++) for (let d = 0; d < dim; d++) coef[(4 * i + k) * dim + d] = rows[k]![d]!;
  });
  const stored = knots.map((p) => p.slice());
  let segIndex = 0;
  let segT = 0;

  /** Sets segIndex/segT for u; 'left' takes the segment ending at a joint. */
  function locate(u: number, side: Side): void {
    const x = clamp01(u) * n;
    let i = Math.floor(x);
    if (i >= n) {
      segIndex = n - 1;
      segT = 1;
      return;
    }
    let t = x - i;
    if (side === 'left' && t === 0 && i > 0) {
      i -= 1;
      t = 1;
    }
    segIndex = i;
    segT = t;
  }

  function atInto<T extends NumericArray>(u: number, out: T, offset = 0): T {
    const uc = u > 0 ? (u < 1 ? u : 1) : 0;
    const x = uc * n;
    const k = Math.round(x);
    if (Math.abs(x - k) < 1e-9 && (x === k || k / n === uc)) {
      const p = stored[k]!;
      for (let d = 0; d < dim; d++) out[offset + d] = p[d]!;
      return out;
    }
    const i = x < n ? Math.floor(x) : n - 1;
    const t = x - i;
    const base = 4 * i * dim;
    for (let d = 0; d < dim; d++) {
      const j = base + d;
      out[offset + d] = ((coef[j]! * t + coef[j + dim]!) * t + coef[j + 2 * dim]!) * t + coef[j + 3 * dim]!;
    }
    return out;
  }

  function derivativeInto<T extends NumericArray>(u: number, order: number, out: T, side: Side = 'right'): T {
    locate(u, side);
    const t = segT;
    const base = 4 * segIndex * dim;
    const scale = n ** order;
    for (let d = 0; d < dim; d++) {
      const a = coef[base + d]!;
      const b = coef[base + dim + d]!;
      const c = coef[base + 2 * dim + d]!;
      const e = coef[base + 3 * dim + d]!;
      let v: number;
      if (order === 0) v = ((a * t + b) * t + c) * t + e;
      else if (order === 1) v = (3 * a * t + 2 * b) * t + c;
      else if (order === 2) v = 6 * a * t + 2 * b;
      else if (order === 3) v = 6 * a;
      else v = 0;
      out[d] = v * scale;
    }
    return out;
  }

  function checkOrder(fn: string, order: number): void {
    if (!Number.isInteger(order) || order < 0) {
      throw new RangeError(`${fn}: order must be an integer >= 0, got ${order}`);
    }
  }

  return {
    dimension: dim,
    segments: n,
    degree,
    knots: stored,
    coefficients: coef,
    at: (u) => atInto(u, new Array<number>(dim)),
    atInto,
    derivative(u, order = 1) {
      checkOrder('derivative', order);
      return derivativeInto(u, order, new Array<number>(dim));
    },
    derivativeSided(u, order, side) {
      checkOrder('derivativeSided', order);
      return derivativeInto(u, order, new Array<number>(dim), side);
    },
    derivativeInto,
    segmentOf(u): SegmentLocation {
      locate(u, 'right');
      return { index: segIndex, localU: segT };
    },
    hermiteGeometry(i) {
      if (!Number.isInteger(i) || i < 0 || i >= n) {
        throw new RangeError(`hermiteGeometry: i must be an integer in [0, ${n - 1}], got ${i}`);
      }
      const row = (k: number): number[] =>
        Array.from(coef.subarray((4 * i + k) * dim, (4 * i + k + 1) * dim));
      const [a, b, c] = [row(0), row(1), row(2)];
      return [stored[i]!.slice(), stored[i + 1]!.slice(), c, c.map((cd, d) => 3 * a[d]! + 2 * b[d]! + cd)];
    },
  };
}
