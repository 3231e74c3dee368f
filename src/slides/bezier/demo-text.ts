import { messages } from '../../i18n';

/** The words of slide `bezier`'s demo (English, the source). */
export default messages('slides/bezier/demo-text', {
  slopeNone: 'none (p1 = p2)',
  slopeVertical: 'vertical',
  caption: (tangentNote: string) => `Control polygon and curve; ${tangentNote}: P′(0)/3, P′(1)/3`,
  /** Words under the matrices (TeX text). */
  tex: { hermite: 'Hermite ', conversion: 'conversion ', bezier: 'Bézier ' },
  bullets: [
    'Four control points instead of end points and tangents',
    'p1 and p4 are on the curve; p2 and p3 are off it',
  ],
  casteljau: 'de Casteljau at u: q = lerps of p, r = of q',
  hodoCaption: 'Hodograph: the curve of P′(u), from O',
  hEntry: (row: number, column: number, term: string) => `H row ${row}, column ${column}: multiplies ${term}`,
  cEntry: (row: number, column: number, term: string) =>
    `C row ${row}, column ${column}: multiplies p${column}, into ${term}`,
  mbEntry: (row: number, column: number) => `M_B row ${row}, column ${column}: multiplies p${column}`,
  describeHodograph: (from: string, to: string, u: string, d: string, speed: string) =>
    `The hodograph of the Bézier curve: P′(u) drawn from the origin, a parabola-like quadratic curve from 3(p2 − p1) = ${from} to 3(p4 − p3) = ${to}. At u = ${u}, P′ = ${d}, speed ${speed}.`,
  tangentAt0: (d: string, slope: string) => `${d}, slope dy/dx = ${slope}`,
  describe: (p1: string, p4: string, d0: string, u: string, at: string) =>
    `Bézier curve from p1 ${p1} to p4 ${p4}; it leaves p1 towards p2 with P′(0) = ${d0}, three times p2 − p1, and arrives at p4 from the direction of p3. At u = ${u} the curve is at ${at}`,
  casteljauLands: (gap: string | null) =>
    `; de Casteljau's three rounds of interpolation land ${gap === null ? 'exactly' : `${gap} away`} on it.`,
  end: '.',
});
