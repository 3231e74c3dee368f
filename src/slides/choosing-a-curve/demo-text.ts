import { messages, num } from '../../i18n';

/** The words of slide `choosing-a-curve`'s demo (English, the source). */
export default messages('slides/choosing-a-curve/demo-text', {
  aspects: {
    interpolation: 'Interpolation vs. approximation',
    complexity: 'Complexity: efficiency vs. flexibility',
    continuity: 'Continuity',
    local: 'Global vs. local control',
  },
  names: {
    catmullRomThrough: 'Catmull-Rom: through the points (match data)',
    bezierPulled: 'Bézier: pulled towards them (design)',
    lagrange: 'Lagrange',
    catmullRom: 'Catmull-Rom',
    linear: 'Linear segments',
    natural: 'Natural cubic spline',
  },
  verdicts: {
    none: 'The answer:',
    both: 'Not quite: only Lagrange changes everywhere.',
    lagrange: 'Right: Lagrange changes everywhere, Catmull-Rom only near p4.',
    neither: 'Not quite: Catmull-Rom changes only near p4, Lagrange everywhere.',
  },
  cost: (segments: number, degree: number) =>
    `${segments === 1 ? 'one piece' : `${segments} pieces`} of degree ${degree}: ${degree} multiply-adds per coordinate per point; ${segments === 1 ? 'one more point raises the degree' : 'one more point adds a piece'}`,
  bullets: [
    'Interpolation vs. approximation: match data vs. design',
    'Complexity: efficiency vs. flexibility; cubic is sufficient in general',
    'Continuity',
    'Global vs. local control',
  ],
  compare: 'Compare',
  question: 'Drag p4: which curve changes from end to end?',
  prediction: 'Your prediction',
  guesses: { both: 'both', lagrange: 'only the Lagrange polynomial', neither: 'neither: only near p4' },
  caption: 'compare',
  through: 'passes through all 7',
  misses: (by: number) => `misses a point by up to ${num(by, 2)}`,
  joints: (k: number) => `joints C${k}`,
  dragAPoint: 'drag a point',
  moved: (percent: number) => `${percent}% of it moved`,
  fact: (name: string, fact: string) => `${name}: ${fact}`,
  before: (name: string) => `${name} before your drag (faint)`,
  answer: (lagrange: number, catmullRom: number) =>
    `Lifting p4 by 0.3 moves ${lagrange}% of Lagrange, all but its knots (global), and ${catmullRom}% of Catmull-Rom, p2 to p6 (local).`,
  describe: (aspect: string, facts: readonly string[]) =>
    `${aspect} on the same 7 points. ${facts.join('. ')}.`,
});
