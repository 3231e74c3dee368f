/** Dense linear solve for the small systems on the slides (Vandermonde, RBF). */

/**
 * Solves A X = B by Gaussian elimination with partial pivoting; A is n×n, B is n×k (rows).
 * Throws a RangeError naming `fn` if A is singular to working precision. Inputs are not modified.
 */
export function solveLinear(
  a: readonly (readonly number[])[],
  b: readonly (readonly number[])[],
  fn = 'solveLinear',
): number[][] {
  const n = a.length;
  if (b.length !== n) throw new RangeError(`${fn}: A has ${n} rows but B has ${b.length}`);
  const A = a.map((row, i) => {
    if (row.length !== n) throw new RangeError(`${fn}: A[${i}] has ${row.length} entries, expected ${n}`);
    return row.slice();
  });
  const B = b.map((row) => row.slice());
  let norm = 0;
  for (const row of A) for (const x of row) norm = Math.max(norm, Math.abs(x));
  for (let col = 0; col < n; col++) {
    let piv = col;
    for (let r = col + 1; r < n; r++) if (Math.abs(A[r]![col]!) > Math.abs(A[piv]![col]!)) piv = r;
    if (!(Math.abs(A[piv]![col]!) > norm * n * 1e-14)) {
      throw new RangeError(`${fn}: the matrix is singular (no pivot in column ${col})`);
    }
    [A[col], A[piv]] = [A[piv]!, A[col]!];
    [B[col], B[piv]] = [B[piv]!, B[col]!];
    const pr = A[col]!;
    const pb = B[col]!;
    for (let r = col + 1; r < n; r++) {
      const row = A[r]!;
      const f = row[col]! / pr[col]!;
      if (f === 0) continue;
      for (let c = col; c < n; c++) row[c] = row[c]! - f * pr[c]!;
      const rb = B[r]!;
      for (let c = 0; c < rb.length; c++) rb[c] = rb[c]! - f * pb[c]!;
    }
  }
  for (let r = n - 1; r >= 0; r--) {
    const row = A[r]!;
    const rb = B[r]!;
    for (let c = r + 1; c < n; c++) {
      const xc = B[c]!;
      for (let k = 0; k < rb.length; k++) rb[k] = rb[k]! - row[c]! * xc[k]!;
    }
    for (let k = 0; k < rb.length; k++) rb[k] = rb[k]! / row[r]!;
  }
  return B;
}
