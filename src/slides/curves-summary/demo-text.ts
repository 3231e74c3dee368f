import { messages } from '../../i18n';

/** The words of slide `curves-summary`'s demo (English, the source). */
export default messages('slides/curves-summary/demo-text', {
  names: {
    linear: 'linear',
    lagrange: 'Lagrange',
    hermite: 'Hermite*',
    bezier: 'Bézier',
    catmullRom: 'Catmull-Rom',
    natural: 'natural spline',
  },
  yes: 'yes',
  no: 'no',
  all7: 'all 7',
  twoAndTangents: '2 + 2 tangents',
  none: 'none',
  caption: 'Six schemes, seven points; Bézier meets only p1, p4, p7',
  headers: ['scheme', 'through points', 'local', 'continuity', 'points / segment'],
  show: (name: string) => `show ${name}`,
  goTo: (name: string) => `${name}: go to its slide`,
  footnote:
    '* Hermite with Catmull-Rom tangents: it lies under the Catmull-Rom curve. Continuity: what the scheme guarantees at every joint, for any points (Lagrange: one polynomial, no joints). † C1 where a joint’s handles are mirrored.',
  measured: 'Measured at the joints of these seven points',
  measuredName: (name: string) => `${name}:`,
  range: (name: string, lo: string, hi: string) => `${name} (y from ${lo} to ${hi})`,
  noCurve: 'no curve',
  describe: (lo: string, hi: string, shown: readonly string[]) =>
    `Seven points with y from ${lo} to ${hi}. Shown: ${shown.length ? shown.join('; ') : 'no curve'}. Overshoot beyond the points' range shows which schemes wiggle.`,
});
