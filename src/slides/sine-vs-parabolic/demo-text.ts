import { messages } from '../../i18n';

/** The words of slide `sine-vs-parabolic`'s demo (English, the source). */
export default messages('slides/sine-vs-parabolic/demo-text', {
  /** The prediction's options (GAP_ANSWERS): how far apart the two objects get, as a fraction of the path. */
  gaps: { small: 'under 5 %', tenth: 'about 10 %', quarter: 'about 25 %' },
  equal: 'equal',
  lower: (parabolic: boolean) => `${parabolic ? 'parabolic' : 'sine'} lower`,
  fewer: (parabolic: boolean) => `${parabolic ? 'parabolic' : 'sine'} fewer`,
  vJumps: '∞ (v jumps)',
  topSpeed: (which: string) => `top speed: ${which}`,
  peakA: (which: string) => `peak |a|: ${which}`,
  jumpsOfA: (which: string, sine: string, parabolic: string) =>
    `jumps of a: ${which} (largest ${sine} vs ${parabolic})`,
  caption: 'One path, one clock: sine (top) and parabolic (bottom) in lockstep',
  sine: 'sine',
  parabolic: 'parabolic',
  vCaption: 'v(t): drag t1, t2',
  aCaption: 'a(t): the jumps',
  gapCaption: 'gap s_sine − s_parabolic',
  peaksCaption: 'Peaks: “gentler” depends on the measure',
  headers: ['ease', 'peak v', 'peak |a|', 'a jumps'],
  knotAt: (key: string, t: string) => `${key} (parabolic) at t = ${t}`,
  question: 'The two objects look alike. How far apart do they get?',
  atMost: 'At most',
  right: 'Right: ',
  no: 'No: ',
  answer: (mark: string, percent: string) => `${mark}at most ${percent} % of the path: too little to see.`,
  largestGap: 'Largest gap',
  gapRevealed: 'Δs: sine − parabolic',
  gapHidden: 'Δs: predict first',
  ahead: (sine: boolean, by: string, m: string, t: string) =>
    `${sine ? 'sine' : 'parabolic'} ahead by ${by} of the path (${m} m) at t = ${t}`,
  describe: (t1: string, t2: string, words: readonly string[]) =>
    `Sine and parabolic ease with t1 = ${t1}, t2 = ${t2}. ${words.join('. ')}.`,
  describeGap: (by: string, t: string) =>
    `The sine ease's distance minus the parabolic ease's: at most ${by} of the path, at t = ${t}.`,
  gentlestFirst: 'Gentlest first',
});
