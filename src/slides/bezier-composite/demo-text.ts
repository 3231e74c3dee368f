import { messages } from '../../i18n';

/** The words of slide `bezier-composite`'s demo (English, the source). */
export default messages('slides/bezier-composite/demo-text', {
  c1Short: 'C1: smooth',
  c1Long: 'C1: same direction and same speed on both sides',
  g1Short: 'G1 only',
  g1Long: 'G1: same direction, but the speed jumps (not C1)',
  noKink: (degrees: number) => `no visible kink: the tangents differ by less than ${degrees}°`,
  kinkShort: 'kink!',
  kinkLong: 'a kink: the slope is discontinuous (only C0)',
  guesses: {
    anywhere: 'anywhere: the joint is always smooth',
    collinear: 'on one line through p4',
    mirrored: 'on one line through p4, equally far from it',
  },
  verdicts: {
    none: 'The answer:',
    anywhere:
      'Not quite: the curve always meets at p4 (C0), but with p3 and p5 anywhere its slope jumps there.',
    collinear:
      'Right for the slope: on one line the tangents agree in direction (G1). The speed still jumps unless the spacing is equal too.',
    mirrored:
      'Right, and the strongest answer: equal spacing on one line makes the tangents equal (C1); one line alone already removes the kink (G1).',
  },
  caption: (tangentNote: string) => `Segment 1: p1..p4, segment 2: p4..p7; ${tangentNote}`,
  bullets: ['Control points at consecutive segments need be collinear to avoid a discontinuity of slope'],
  joint: 'p3 and p5 around the joint p4',
  joints: { free: 'free', collinear: 'keep collinear', mirrored: 'collinear, equal spacing' },
  endOf1: '→ end of segment 1',
  separator: ',  ',
  startOf2: '→ start of segment 2',
  angle: (degrees: number) => `tangents' angle (kink from ${degrees}°):`,
  speed: 'speed right / left:',
  question: 'Where must p3 and p5 be for a smooth joint?',
  prediction: 'Your prediction',
  /** Words in the condition G¹ (TeX text). */
  texCollinear: ' collinear',
  atP4: (verdict: string) => `At p4: ${verdict}`,
  describe: (at: string, verdict: string, degrees: string, ratio: string) =>
    `Two Bézier segments meet at p4 ${at}: ${verdict}. The tangents on the two sides differ by ${degrees} degrees; the speed after the joint is ${ratio} times the speed before.`,
});
