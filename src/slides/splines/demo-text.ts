import { messages, num } from '../../i18n';

/** The words of slide `splines`'s demo (English, the source). */
export default messages('slides/splines/demo-text', {
  caption: (tangentNote: string) => `Same five points, four interpolating curves; ${tangentNote}`,
  names: {
    lagrange: 'Lagrange polynomial (degree 4)',
    catmullRom: 'Catmull-Rom spline',
    natural: 'Natural cubic spline',
    hermite: 'Hermite, your tangent at p3',
  },
  bullets: [
    'A spline is a piecewise polynomial',
    'A springy wire minimizes bending energy',
    'Aim for zero curvature, else even bends',
    'Cubic: the lowest degree that allows C1',
  ],
  energy: 'Bending energy (smaller is smoother):',
  tension: 'Catmull-Rom tension s',
  costsMore: (extra: number) => `Your tangent costs ${num(extra, 1)} more than the natural spline's.`,
  equals: 'Your tangent equals the natural spline’s: the same curve, the least energy.',
  describe: (lagrange: number, tension: number, catmullRom: number, natural: number, hermite: number) =>
    `Five points joined four ways. Bending energies: Lagrange ${num(lagrange, 1)}, Catmull-Rom (s = ${tension}) ${num(catmullRom, 1)}, natural spline ${num(natural, 1)} (the least), Hermite with the edited tangent at p3 ${num(hermite, 1)}.`,
  tangentAtP3: 'tangent at p3',
});
