import { clamp01 } from '../checks';
import type { Curve, Side } from '../types';

/** Below this |P′| (world units per unit u) a derivative counts as zero: the slides' long-standing 1e-9. */
export const ZERO_SPEED = 1e-9;
/** Orders tried: a cubic's P‴ is constant, so a cubic with P′ = P″ = P‴ = 0 at u is standing still. */
const MAX_ORDER = 3;

let scratch = new Float64Array(3);

/**
 * The direction of travel atan2(P′y, P′x) in radians (x and y: the first two coordinates), without
 * allocating. Where the curve stops (|P′| <= ZERO_SPEED: a cusp, or coincident controls) the direction
 * of travel still has a limit: the first non-zero derivative P^(k) points the way, since
 * P′(u + h) ≈ h^(k−1)/(k − 1)! P^(k)(u). The limit is taken from the right (from the left at u = 1,
 * where the sign (−1)^(k−1) applies). A curve that does not move at all returns `fallback` (default 0,
 * what the slides did; pass the last heading to keep an object's orientation).
 */
export function heading(curve: Curve, u: number, fallback = 0): number {
  const dim = curve.dimension;
  if (dim < 2) throw new RangeError(`heading: curve must have dimension >= 2, got ${dim}`);
  if (scratch.length < dim) scratch = new Float64Array(dim);
  const x = clamp01(u);
  const side: Side = x === 1 ? 'left' : 'right';
  for (let order = 1; order <= MAX_ORDER; order++) {
    curve.derivativeInto(x, order, scratch, side);
    const dx = scratch[0]!;
    const dy = scratch[1]!;
    if (Math.hypot(dx, dy) > ZERO_SPEED) {
      const sign = side === 'left' && order % 2 === 0 ? -1 : 1;
      return Math.atan2(sign * dy, sign * dx);
    }
  }
  return fallback;
}
