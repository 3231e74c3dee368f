import { messages, num } from '../../i18n';

/** The words of slide `lagrange-wiggle`'s demo (English, the source). */
export default messages('slides/lagrange-wiggle/demo-text', {
  guesses: {
    ends: 'near the ends, in the flat region',
    peak: 'at the peak, x = 0',
    flank: "on the bell's sides",
  },
  where: {
    ends: 'near the ends, in the flat region',
    peak: 'at the peak',
    flank: "on the bell's sides, between the knots",
  },
  wrongAt: (n: number, where: string, at: string, error: number) =>
    `P${n} goes wrong ${where} (${at}): error ${num(error, 2)}.`,
  noWiggle: (head: string, spline: number, knots: number) =>
    `${head} That is about the spline's error (${num(spline, 2)}): with ${knots} knots neither follows the bell; no wiggle yet.`,
  wiggle: (head: string, ratio: number, spline: number) =>
    `${head} ${ratio}× the spline's error (${num(spline, 2)}): the wiggle.`,
  lagrangeCaption: 'Lagrange polynomial',
  splineCaption: 'Natural cubic spline',
  original: 'original 1/(1+25x²)',
  lagrangeSeries: 'Lagrange Pₙ',
  splineSeries: 'natural spline',
  degree: 'Degree n (n + 1 equally spaced knots)',
  question: 'Pₙ passes through the same knots. Where does it go wrong?',
  prediction: 'Your prediction',
  theAnswer: 'The answer:',
  right: (n: number) => `Right, at n = ${n}.`,
  notAt: (n: number) => `Not at n = ${n}: see below.`,
  error: (e: number, off: '' | 'up' | 'down') =>
    `error ${num(e, 2)}${off === 'up' ? ' ↑ off the chart' : off === 'down' ? ' ↓ off the chart' : ''}`,
  lagrangeError: (n: number, e: number) => `Lagrange P${n}: error ${num(e, 2)}`,
  lagrangeHidden: (n: number) => `Lagrange P${n}: ?`,
  splineError: (e: number) => `Natural spline: error ${num(e, 2)}`,
  notWiggly: 'Not wiggly yet, but already nonlocal: every knot moves the whole polynomial.',
  tooWiggly: 'Too wiggly, and nonlocal: every knot moves the whole polynomial. This method is poor.',
  smallError: (n: number, e: number) => `P${n}: error ${num(e, 2)}`,
  smallHidden: (n: number) => `P${n}: ?`,
  describeSmall: (n: number, e: number, x: number) =>
    `P${n} on the bell: largest error ${num(e, 2)} near x = ±${num(x, 2)}.`,
  describeSmallHidden: (n: number) => `P${n}, hidden until the answer is revealed.`,
  describeLeft: (knots: number, answer: string) =>
    `${knots} equally spaced knots on the bell 1/(1+25x²). ${answer}`,
  describeLeftHidden: (knots: number, n: number) =>
    `${knots} equally spaced knots on the bell 1/(1+25x²); the polynomial P${n} is hidden until you predict.`,
  describeRight: (knots: number, e: number) =>
    `The natural cubic spline through the same ${knots} knots stays within ${num(e, 2)} of the bell.`,
});
