import { messages } from '../../i18n';

/** The words of slide `sine-linear-ease`'s demo (English, the source). */
export default messages('slides/sine-linear-ease/demo-text', {
  caption: 'Spacing chart',
  vCaption: 'v(t): drag k1, k2',
  aCaption: 'a(t): smooth at k1, k2',
  aHidden: 'a(t)',
  cruise: 'Cruise',
  question: 'Does a(t) jump at k1 and k2?',
  prediction: 'Your prediction',
  guesses: { jumps: 'Yes, a step', smooth: 'No, continuous' },
  right: 'Right: ',
  no: 'No: ',
  answer: 'a = 0 on both sides: each quarter sine meets the cruise flat.',
  knotAt: (key: string, t: string) => `${key} at t = ${t}`,
  velocityJumps: 'the velocity itself jumps',
  by: (v: string) => `by ${v}`,
  describeAccel: (jumps: readonly string[], k1: string, k2: string) =>
    `Acceleration of the sine–linear ease: it jumps at t = 0 and t = 1 (${jumps.join(', ')}), and passes through 0 without a jump at k1 = ${k1} and k2 = ${k2}, where the quarter sines meet the cruise.`,
  cruiseValue: (v: string, a: string) => `v = 1/f = ${v}, peak |a| = ${a}`,
  easesIn: (k1: string) => `eases in until t = ${k1}`,
  startsAbruptly: 'starts abruptly (k1 = 0)',
  easesOut: (k2: string) => `eases out from t = ${k2}`,
  stopsAbruptly: 'stops abruptly (k2 = 1)',
  describe: (easeIn: string, cruise: string, easeOut: string, f: string) =>
    `Sine ease-in, constant velocity, sine ease-out: the object ${easeIn}, cruises at ${cruise} between, and ${easeOut}. The pieces cover f = ${f}; dividing by f makes s(1) = 1.`,
});
