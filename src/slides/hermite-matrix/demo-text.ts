import { messages, num } from '../../i18n';

/** The words of slide `hermite-matrix`'s demo (English, the source). */
export default messages('slides/hermite-matrix/demo-text', {
  caption: (tangentNote: string) => `Composite Hermite curve sharing p′2 at the joint; ${tangentNote}`,
  segment: 'Segment i',
  segments: { '1': 'i = 1: p1 → p2', '2': 'i = 2: p2 → p3' },
  parameter: 'Parameter u',
  describe: (k: number, u: number, x: string, y: string) =>
    `Two Hermite segments through p1, p2, p3 sharing the tangent at p2. Segment ${k}, from p${k} to p${k + 1}, is highlighted; at u = ${num(u, 2)} it is at (${x}, ${y}).`,
  rowOfM: (weight: string, row: number) => ` × ${weight} (row ${row} of M)`,
  mEntry: (row: number, column: number, value: string, term: string) =>
    `M row ${row}, column ${column}: ${value}, multiplies ${term}`,
  bEntry: (row: number, term: string, axis: string) => `B row ${row} (${term}), ${axis}`,
});
