import { arcLength } from '../../src/math';
import type { Curve } from '../../src/math';

/** The 8-point 3-D Catmull-Rom of the benchmark (same points for three.js). */
export const BENCH_POINTS: number[][] = [
  [0, 0, 0],
  [1, 2, 0.5],
  [3, 2.5, -1],
  [4, 0.5, 0],
  [6, 1, 2],
  [7, 3.5, 1],
  [9, 3, -0.5],
  [10, 0, 0],
];

/** Worst relative error of the spacing between successive samples and of their positions along the arc. */
export function spacingErrors(curve: Curve, us: ArrayLike<number>): { spacing: number; position: number } {
  const L = arcLength(curve);
  const m = us.length - 1;
  const ideal = L / m;
  let spacing = 0;
  let position = 0;
  let prevU = 0;
  let prevS = 0;
  for (let k = 1; k <= m; k++) {
    const u = us[k]!;
    const s = prevS + arcLength(curve, prevU, u);
    spacing = Math.max(spacing, Math.abs(s - prevS - ideal) / ideal);
    position = Math.max(position, Math.abs(s - k * ideal) / L);
    prevU = u;
    prevS = s;
  }
  return { spacing, position };
}
