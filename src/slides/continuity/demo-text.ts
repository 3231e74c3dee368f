import { messages, num } from '../../i18n';

/** The words of slide `continuity`'s demo (English, the source). */
export default messages('slides/continuity/demo-text', {
  /** The orders of continuity, -1 (none) to 2, as the buttons and readouts name them. */
  orders: ['none', 'C0', 'C1', 'C2'],
  allContinuous: 'C2: P, P′, P″ all continuous',
  jumps: (order: string, what: string, by: number) => `${order}: ${what} jumps by ${num(by, 2)}`,
  verdictOnly: (order: string) => `The arcs are now only ${order}: press C1 to get back to the question.`,
  verdictC1: 'C1 only: the κ plot steps at the joint, so P″ jumps.',
  verdictC2: 'C2: κ is continuous at the joint.',
  rightC1: 'Right: only C1. κ steps at the joint.',
  rightC2: 'Right: C2, κ has no step.',
  wrongC1: 'Not quite: smooth to the eye, but κ steps: only C1.',
  wrongC2: 'Not quite: κ has no step here: C2.',
  arcsCaption: 'Two circular arcs and their curvature comb',
  cubicsCaption: 'Two cubic segments and their comb',
  kappaCubics: 'κ(u) of the cubics',
  kappaArcs: 'κ(u) of the arcs',
  /** Words beside the definitions (TeX text). */
  tex: { position: 'position', direction: 'direction', tangent: 'tangent', curvature: 'curvature' },
  combNote: 'Comb teeth: κ; a step is a curvature jump.',
  theta: 'Arc 2 tangent θ',
  kappa: 'Arc 2 curvature κ (arc 1: 1)',
  arcs: 'Arcs:',
  cubics: 'Cubics:',
  question: 'Same tangent at the joint: C1 or C2?',
  prediction: 'Your prediction',
  guesses: { C1: 'C1 only', C2: 'C2: it looks smooth' },
  arc2Start: 'arc 2 start',
  segment1: 'κ(u), segment 1',
  segment2: 'κ(u), segment 2',
  stepC1: 'κ steps: C1',
  noStepC2: 'no step: C2',
  theArcs: 'The two arcs',
  theCubics: 'The two cubics',
  describeStep: (what: string, order: string, from: number, to: number) =>
    `${what} meet with ${order}. The curvature comb and the plot of κ(u) step from ${num(from, 2)} to ${num(to, 2)} at the joint.`,
  describeNoStep: (what: string, order: string) =>
    `${what} meet with ${order}. The curvature comb and the plot of κ(u) have no step at the joint.`,
});
