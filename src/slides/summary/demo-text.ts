import { messages } from '../../i18n';

/** The words of slide `summary`'s demo (English, the source). */
export default messages('slides/summary/demo-text', {
  stages: {
    keys: 'Keys',
    curve: 'Space curve (Catmull-Rom)',
    table: 'Arc-length table',
    speed: 'Speed curve',
    frames: 'In-betweens',
  },
  speedCurve: 'Speed curve',
  eases: { sine: 'sine', parabolic: 'parabolic', constant: 'constant' },
  frames: 'In-betweens (frames)',
  references: 'References',
  /** A reference: the authors, the title (kept in its own language), where. */
  parent: {
    before: 'R. Parent, ',
    title: 'Computer Animation: Algorithms and Techniques',
    after: ', ch. 3 and app. B.',
  },
  igarashi: {
    before: 'T. Igarashi, T. Moscovich, J. F. Hughes, “',
    title: 'Spatial Keyframing for Performance-driven Animation',
    after: '”, SCA 2005.',
  },
  caption: 'keys → curve → table → speed → in-betweens',
  keysValue: (n: number) => `${n} keys set by the animator`,
  curveValue: (length: string) => `through every key, length ${length}`,
  tableValue: (rows: number) => `${rows} rows: s ↔ u`,
  speedValue: (ease: string, peak: string) => `${ease}: s(t), peak v ${peak}`,
  framesValue: (n: number) => `${n} steps of t: ${n + 1} frames, both ends included`,
  describe: (length: string, keys: number, ease: string, n: number, constant: boolean) =>
    `A character runs along a Catmull-Rom curve of length ${length} through ${keys} keys with the ${ease} speed curve; ${n} in-betweens at equal time steps ${constant ? 'are evenly spaced' : 'bunch near the ends'}.`,
});
