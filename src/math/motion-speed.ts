import type { Motion } from './speed';

/**
 * How the table's error is felt: the speed |dP/dt| the viewer sees. A linear table lookup makes u(s)
 * piecewise linear, so even s = t gives a speed that jumps at every row; the precise inversion holds
 * it at L. A central difference of the motion (step h in t, one-sided at the ends).
 */
export function motionSpeed(motion: Motion, t: number, h = 1e-4): number {
  const a = Math.max(0, t - h);
  const b = Math.min(1, t + h);
  if (!(b > a)) return 0;
  const p = motion(a);
  const q = motion(b);
  let d = 0;
  for (let i = 0; i < p.length; i++) d += (q[i]! - p[i]!) ** 2;
  return Math.sqrt(d) / (b - a);
}

/** The largest distance between two motions' points over `samples` + 1 equal times (position error). */
export function largestPositionGap(a: Motion, b: Motion, samples = 400): number {
  let worst = 0;
  for (let k = 0; k <= samples; k++) {
    const p = a(k / samples);
    const q = b(k / samples);
    let d = 0;
    for (let i = 0; i < p.length; i++) d += (q[i]! - p[i]!) ** 2;
    worst = Math.max(worst, Math.sqrt(d));
  }
  return worst;
}
