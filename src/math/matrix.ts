import type { Matrix4, Point, Row4 } from './types';

/** Small fixed-size matrix helpers for the lecture's 4x4 basis matrices (row-major). */

/** Builds a Matrix4 from four rows (checks the shape). */
export function matrix4(rows: readonly (readonly number[])[]): Matrix4 {
  if (rows.length !== 4 || rows.some((r) => r.length !== 4)) {
    throw new RangeError('matrix4: rows must be 4 rows of 4 numbers');
  }
  return rows.map((r) => [r[0], r[1], r[2], r[3]] as Row4) as unknown as Matrix4;
}

/** Matrix product A × B of two 4x4 matrices. */
export function multiply4(a: Matrix4, b: Matrix4): Matrix4 {
  const rows: number[][] = [];
  for (let i = 0; i < 4; i++) {
    const row: number[] = [];
    for (let j = 0; j < 4; j++) {
      let sum = 0;
      for (let k = 0; k < 4; k++) sum += a[i]![k]! * b[k]![j]!;
      row.push(sum);
    }
    rows.push(row);
  }
  return matrix4(rows);
}

/**
 * The four products a_{r,k} b_{k,c} (k = 1..4) whose sum, in this order, is entry (r, c) of A × B
 * exactly as multiply4 computes it: the terms a step-through of the product shows, one entry at a time.
 */
export function productTerms(a: Matrix4, b: Matrix4, r: number, c: number): [number, number, number, number] {
  if (![r, c].every((i) => Number.isInteger(i) && i >= 0 && i < 4))
    throw new RangeError(`productTerms: r and c must be 0..3, got ${r}, ${c}`);
  return [0, 1, 2, 3].map((k) => a[r]![k]! * b[k]![c]!) as [number, number, number, number];
}

/** Row vector times matrix: vᵀ M (four numbers). */
export function rowTimesMatrix4(v: readonly number[], m: Matrix4): [number, number, number, number] {
  const out: [number, number, number, number] = [0, 0, 0, 0];
  for (let j = 0; j < 4; j++) {
    out[j] = v[0]! * m[0][j]! + v[1]! * m[1][j]! + v[2]! * m[2][j]! + v[3]! * m[3][j]!;
  }
  return out;
}

/** M G for a 4x4 M and four points G (rows): the power-basis coefficients [a, b, c, d] per dimension. */
export function matrixTimesPoints(m: Matrix4, g: readonly Point[]): number[][] {
  const dim = g[0]!.length;
  return m.map((row) => {
    const out = new Array<number>(dim).fill(0);
    for (let k = 0; k < 4; k++) {
      const w = row[k]!;
      const p = g[k]!;
      for (let d = 0; d < dim; d++) out[d]! += w * p[d]!;
    }
    return out;
  });
}
