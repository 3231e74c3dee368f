import { messages, num } from '../../i18n';

/** The words of slide `interpolation-problem`'s demo (English, the source). */
export default messages('slides/interpolation-problem/demo-text', {
  goodCaption: 'desired result: Catmull-Rom spline',
  badCaption: 'undesired result',
  badLegend: 'Undesired result',
  badLabels: { linear: 'linear (kinks)', lagrange: 'Lagrange, degree 5 (overshoots)' },
  overshoot: 'Overshoot: how far above the highest key or below the lowest the path goes:',
  question: 'Which one would an animator want, and what goes wrong in the other?',
  answer: ['Need a smooth interpolation with user control'],
  key: (n: number) => `key ${n}`,
  badCaptionLinear: 'undesired result: linear (kinks at every key)',
  badCaptionLagrange: 'undesired result: Lagrange polynomial (overshoots)',
  readout: (good: number, linear: boolean, bad: number) =>
    `Catmull-Rom ${num(good, 2)}, ${linear ? 'linear' : 'Lagrange'} ${num(bad, 2)}`,
  describeGood: (over: number) =>
    `A smooth Catmull-Rom path through the six keys; it goes at most ${num(over, 2)} above the highest key or below the lowest.`,
  describeLinear:
    'Straight lines between the six keys: the path kinks at every key, so the object turns abruptly there.',
  describeLagrange: (over: number) =>
    `One degree-5 polynomial through the six keys: between them it goes ${num(over, 2)} beyond the highest or lowest key.`,
});
