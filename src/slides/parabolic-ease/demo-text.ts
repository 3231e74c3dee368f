import { messages } from '../../i18n';

/** The words of slide `parabolic-ease`'s demo (English, the source). */
export default messages('slides/parabolic-ease/demo-text', {
  vCaption: 'v(t): a trapezoid of area 1; drag t1 and t2',
  aCaption: 'a(t): A, 0, −D: four jumps',
  aCaptionJumps: (n: number) => `a(t): A, 0, −D: ${n} jumps`,
  aHidden: 'a(t): A, 0, −D',
  question: 'How often does the acceleration jump?',
  prediction: 'Your prediction',
  guesses: { none: 'Never', two: 'Twice', four: 'Four times' },
  right: 'Right: ',
  no: 'No: ',
  whereFour: '0 → A at 0, A → 0 at t1, 0 → −D at t2, −D → 0 at 1',
  whereTwo: 'at 0, at t1 = t2 (A → −D at once) and at 1',
  answer: (mark: string, n: number, where: string) => `${mark}${n} times: ${where}. The sine jumps twice.`,
  knotAt: (key: string, t: string) => `${key} at t = ${t}`,
  /** Words in the live formula when a phase is instantaneous (TeX text). */
  texJump: '(a jump)',
  velocityJumpsAt: (t: string) => `the velocity jumps at t = ${t}`,
  jumpAt: (t: string, from: string, to: string) => `at t = ${t} from ${from} to ${to}`,
  describeAccel: (n: number, jumps: readonly string[]) => `Acceleration: ${n} jumps, ${jumps.join('; ')}.`,
  area: (a: string) => `area = ${a}`,
  describe: (A: string, t1: string, v0: string, t2: string, D: string, area: string) =>
    `Velocity rises at A = ${A} until t1 = ${t1}, stays at v0 = ${v0} until t2 = ${t2}, then falls at ${D} per unit time to 0. The trapezoid's area, the distance travelled, is ${area}.`,
});
