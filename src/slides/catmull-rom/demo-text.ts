import { messages } from '../../i18n';

/** The words of slide `catmull-rom`'s demo (English, the source). */
export default messages('slides/catmull-rom/demo-text', {
  guesses: {
    smooth: 'passes smoothly through it',
    corners: 'a corner, at full speed',
    stops: 'a corner, and it stops there',
  },
  verdicts: {
    none: 'The tangents s(p_{i+1} − p_{i−1}) are 0: straight pieces, and the curve stops at every point.',
    smooth:
      'Not quite: with s = 0 every tangent is 0, so the pieces are straight and the curve stops at each point.',
    corners:
      'Half right: straight pieces with corners, but not at full speed: the tangents are 0, so it stops at each point.',
    stops:
      'Right: every tangent s(p_{i+1} − p_{i−1}) is 0, so each piece is straight and starts and ends at rest.',
  },
  caption: (tangentNote: string) =>
    `Catmull-Rom spline; rings: the four points of the chosen segment; ${tangentNote}`,
  bullets: [
    'An interpolating cubic spline with built-in C1 continuity',
    'Fewer control points than Hermite/Bézier, but less freedom',
  ],
  segment: 'Segment',
  segmentValue: (i: number) => `p${i} → p${i + 1}, shaped by p${i - 1}…p${i + 2}`,
  tension: 'Tension s: a larger s is looser',
  ends: 'End tangents',
  endsLabels: { extrapolate: 'extrapolate', extra: 'extra points p0, p7' },
  otherTools: 'Other tools:',
  question: 'At s = 0, what does the curve do at each point?',
  prediction: 'Your prediction',
  ticksBunch: 'The ticks (equal steps in u) bunch at every point: the speed is 0 there. ',
  showS0: 'Show s = 0',
  others: (three: string, cardinal: string) => `three.js tension ${three}, cardinal c ${cardinal}`,
  describe: (s: string, seg: number, names: readonly string[], c1: boolean, extrapolated: boolean) =>
    `Catmull-Rom spline through 6 points with tension s = ${s}; segment ${seg} from p${seg} to p${seg + 1} is shaped only by ${names.join(', ')}. ` +
    `Its tangent at p${seg} is parallel to the chord from ${names[0]} to ${names[2]}. ${c1 ? 'Every joint is C1.' : 'With s = 0 the tangents vanish and the curve stops at every point.'} ` +
    `End tangents: ${extrapolated ? 'extrapolated' : 'from the extra points p0 and p7'}.`,
});
