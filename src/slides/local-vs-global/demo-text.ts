import { messages, num } from '../../i18n';

/** The words of slide `local-vs-global`'s demo (English, the source). */
export default messages('slides/local-vs-global/demo-text', {
  guesses: {
    all: 'all of both curves',
    near: 'only the part near p3, in both',
    split: 'all of Lagrange, only near p3 for Catmull-Rom',
  },
  verdicts: {
    none: 'The answer:',
    all: 'Not quite: Catmull-Rom moves only near p3.',
    near: 'Not quite: the Lagrange polynomial moves everywhere.',
    split: 'Right: global on the left, local on the right.',
  },
  question: 'Drag p3: which part of each curve moves?',
  prediction: 'Your prediction',
  answer: (crEnd: number) =>
    `The weights under the panels say why (P(u) = Σ wᵢ(u) pᵢ): p3's Lagrange weight is non-zero from u = 0 to 1, zero only at the other knots; its Catmull-Rom weight is exactly 0 beyond u = ${num(crEnd, 2)}, the four segments around p3.`,
  lagrangeWeights: 'Lagrange weights over u',
  catmullRomWeights: 'Catmull-Rom weights over u',
  moved: 'Moved:',
  lagrangeGlobal: 'Lagrange (global)',
  catmullRomLocal: 'Catmull-Rom (local)',
  focus: 'Weight drawn: point',
  threshold: 'Highlight where the curve moved more than',
  bullets: ['Faint: the curve before the drag', 'Thick: the part that moved'],
  nothingYet: 'nothing yet: drag a point',
  movedValue: (percent: number, max: number) =>
    `${percent}% of the curve (equal steps of u), by up to ${num(max, 2)}`,
  describeSide: (name: string, text: string) => `${name} through 7 points. Since the last drag ${text}.`,
  weightCaption: (lagrange: boolean, k: number) =>
    `${lagrange ? 'Lagrange' : 'Catmull-Rom'}: weight of p${k} (thick)`,
  revealFirst: 'Weights over u: reveal first',
  describeWeights: (lagrange: boolean, k: number, a: number, b: number) =>
    `The weight of each of the 7 points over u; p${k}'s is highlighted and is non-zero for u from ${num(a, 2)} to ${num(b, 2)}${lagrange ? ', zero only at the other knots' : ', exactly zero elsewhere'}.`,
  weightsHidden: 'The weights are drawn when the answer is revealed.',
});
