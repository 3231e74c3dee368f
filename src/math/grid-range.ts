import { checkFinite, checkInteger } from './checks';

/** The smallest and largest value of each output of f over a box, and where they are. */
export interface GridRange {
  readonly min: readonly number[];
  readonly max: readonly number[];
  /** Where each output is largest (first found on the grid). */
  readonly argmax: readonly (readonly number[])[];
}

/**
 * The range of each output of a vector function over the box [lo, hi] (any dimension), from its values
 * on a grid of `steps` + 1 points per axis, corners included: a lower bound of the true range, exact
 * where the extremes sit on the grid. Used to say how far an interpolation leaves the values it was
 * given (spatial keyframing's blend overshoots its key poses).
 */
export function gridRange(
  f: (x: readonly number[]) => readonly number[],
  lo: readonly number[],
  hi: readonly number[],
  steps: number,
): GridRange {
  const fn = 'gridRange';
  checkInteger(fn, 'steps', steps, 1);
  if (lo.length !== hi.length || lo.length === 0)
    throw new RangeError(
      `${fn}: lo and hi need the same, non-zero dimension, got ${lo.length} and ${hi.length}`,
    );
  lo.forEach((v, d) => (checkFinite(fn, `lo[${d}]`, v), checkFinite(fn, `hi[${d}]`, hi[d])));
  const dim = lo.length;
  const idx = new Array<number>(dim).fill(0);
  let min: number[] | null = null;
  let max: number[] = [];
  let argmax: number[][] = [];
  for (;;) {
    const x = idx.map((k, d) => (k === steps ? hi[d]! : lo[d]! + ((hi[d]! - lo[d]!) * k) / steps));
    const y = f(x);
    if (!min) {
      min = y.slice();
      max = y.slice();
      argmax = y.map(() => x);
    } else {
      y.forEach((v, c) => {
        if (v < min![c]!) min![c] = v;
        if (v > max[c]!) [max[c], argmax[c]] = [v, x];
      });
    }
    let d = 0;
    while (d < dim && ++idx[d]! > steps) idx[d++] = 0;
    if (d === dim) break;
  }
  return { min: min!, max, argmax };
}
