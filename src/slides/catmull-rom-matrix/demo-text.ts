import { messages } from '../../i18n';

/** The words of slide `catmull-rom-matrix`'s demo (English, the source). */
export default messages('slides/catmull-rom-matrix/demo-text', {
  caption: (tangentNote: string) => `The segment p2 → p3 for this s (faint: s = 1/2); ${tangentNote}`,
  tension: 'Tension s (typically 1/2)',
  derivation: 'Derivation:',
  /** Words under the matrices (TeX text). */
  tex: { hermite: 'Hermite ' },
  crEntry: (row: number, column: number) => `Catmull-Rom row ${row}, column ${column}: multiplies p${column}`,
  lectureEntry: (row: number, column: number, value: string) =>
    `Catmull-Rom row ${row}, column ${column}: ${value}, multiplies p${column}`,
  describe: (s: string, t0: string, t1: string, top: readonly string[]) =>
    `One Catmull-Rom segment from p2 to p3 with tension s = ${s}: it leaves p2 with tangent ${t0} = s(p3 − p1) and arrives at p3 with tangent ${t1} = s(p4 − p2). The top row of the Catmull-Rom matrix is ${top.join(', ')}.`,
});
