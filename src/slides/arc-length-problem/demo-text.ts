import { messages } from '../../i18n';

/** The words of slide `arc-length-problem`'s demo (English, the source). */
export default messages('slides/arc-length-problem/demo-text', {
  bullets: [
    'Given u₁ and u₂, find arclength(u₁, u₂)',
    'Given an arc length s and u₁, find u₂ such that arclength(u₁, u₂) = s',
    'Not possible analytically for most curves, e.g., B-splines',
  ],
  problem: 'Problem',
  problems: { length: 'Find the arc length', inverse: 'Find u₂' },
  arcLength: 'arc length s',
  pathCaption: 'The curve P(u): arc (precise) and the naive guess',
  plotCaption: 'Arc length = the area under |P′(u)|; red box: the guess (u₂ − u₁)·L',
  precise: (a: string, b: string, exact: string) => `Precise arclength(${a}, ${b}) = ${exact}`,
  chord: (chord: string, off: string) => `Chord |P(u₂) − P(u₁)| = ${chord} (off by ${off})`,
  uniformGuess: (guess: string, off: string, L: string) => `(u₂ − u₁)·L = ${guess} (off by ${off}), L = ${L}`,
  describeLength: (a: string, b: string, exact: string, chord: string, guess: string) =>
    `Between u1 = ${a} and u2 = ${b} the curve is ${exact} long; the straight chord is ${chord}, the uniform guess (u2 − u1)·L is ${guess}.`,
  clamped: ' (the curve ends first: clamped to u = 1)',
  preciseU2: (u: string, len: string, past: string) => `Precise u₂ = ${u}: arclength(u₁, u₂) = ${len}${past}`,
  naive: (u: string, len: string, off: string) =>
    `Naive u₁ + s/L = ${u}: its arc length is ${len}, off by ${off}`,
  naiveBox: (L: string) => `L = ${L}: the naive guess is the box of height L over [u₁, u₁ + s/L]`,
  describeInverse: (u1: string, s: string, u2: string, naive: string, len: string) =>
    `From u1 = ${u1}, an arc length of ${s} ends at u2 = ${u2}; the naive u1 + s/L = ${naive} covers ${len} instead.`,
});
