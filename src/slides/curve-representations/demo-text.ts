import { messages, num } from '../../i18n';

/** The words of slide `curve-representations`'s demo (English, the source). */
export default messages('slides/curve-representations/demo-text', {
  /** Words in the formulas above the panels (TeX text). */
  tex: { explicit: 'Explicit: ', implicit: 'Implicit: ', parametric: 'Parametric: ' },
  explicitPros: [
    'Good for generating points',
    'For each input a unique output: the circle needs two functions',
  ],
  implicitPros: ['Good for testing if a point is on the curve', 'Bad for generating a sequence of points'],
  parametricPros: [
    'Good for generating a sequence of points',
    'Can be multi-valued in x: the whole circle in one form',
  ],
  good: 'good:',
  bad: 'bad:',
  upper: '+√ upper half',
  lower: '−√ lower half',
  probe: 'probe',
  fProbe: 'f(probe) =',
  pointsPerTurn: 'Points generated per turn (0 < u < 2π)',
  paValue: (u: number, x: number, y: number, k: number, n: number) =>
    `${num(u, 2)} → (${num(x, 2)}, ${num(y, 2)}), point ${k} of ${n}`,
  describeParametric: (u: number, x: number, y: number, k: number, n: number) =>
    `u = ${num(u, 2)}: the point (cos u, sin u) = (${num(x, 2)}, ${num(y, 2)}); ${k} of ${n} points generated so far, in order around the circle.`,
  exNone: 'none (|x| > 1)',
  exOne: '0 only, slope ∞',
  exTwo: (a: number, b: number) => `+${num(a, 2)} or ${num(b, 2)}: two outputs`,
  describeExplicit: (x: number, text: string) =>
    `The circle as two explicit functions, upper and lower half. At x = ${num(x, 2)}, y is ${text}.`,
  on: 'f ≈ 0: the probe is ON the circle',
  inside: 'f < 0: INSIDE the circle',
  outside: 'f > 0: OUTSIDE the circle',
  where: { on: 'on', inside: 'inside', outside: 'outside' },
  describeImplicit: (x: number, y: number, f: number, where: string) =>
    `Probe at (${num(x, 2)}, ${num(y, 2)}): f = ${num(f, 2)}, so it is ${where} the circle.`,
});
