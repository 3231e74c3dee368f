import { messages } from '../../i18n';

/** The words of slide `title`'s demo (English, the source). */
export default messages('slides/title/demo-text', {
  kicker: 'Computer Animation',
  heading: 'Keyframing by Interpolation',
  author: 'Wen-Chieh (Steve) Lin, National Chiao-Tung University',
  /** The source: its words around the book's title (kept in its own language). */
  source: { before: 'after Parent, ', title: 'Computer Animation', after: ', chapter 3 and appendix B' },
  hintDrag: 'Drag a key. ',
  hintKeysEmbed: 'Press K to play or pause.',
  hintKeys: 'Press K to play or pause, → for the next slide.',
  hintReflow: 'Next › at the foot of the screen goes on.',
  hintStudy: 'Scroll down to read on.',
  caption: (frames: readonly number[], inbetweens: number, perGap: number) =>
    `Keys at frames ${frames.join(', ')}; ${inbetweens} in-betweens, ${perGap} per gap`,
  describe: (inbetweens: number) =>
    `A character moves along a smooth path through five keys, at frames 0, 5, 10, 15 and 20; the ${inbetweens} faint copies are the in-between frames, four in each gap, closer together where the keys are closer.`,
  key: (n: number) => `key ${n}`,
});
