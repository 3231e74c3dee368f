import { messages } from '../../i18n';

/** The words of slide `arc-length-table`'s demo (English, the source). */
export default messages('slides/arc-length-table/demo-text', {
  lines: {
    length: 'length L − L_N',
    linear: 'position, linear lookup',
    newton: 'position, + 1 Newton step',
  },
  bullets: [
    'Sample the curve at small intervals of the parameter',
    'Compute the distance between samples',
    'Build a table of arc length for the curve',
  ],
  samples: 'Number of samples N',
  table: 'Table',
  precise: 'Precise',
  /** The speed plot's series of the precise inversion. */
  preciseSeries: 'precise',
  feltCaption: 'Speed of s = t: linear lookup in N rows vs precise',
  positionOff: 'Position off by',
  afterNewton: 'After one Newton step',
  pathCaption: 'Chords between the samples',
  tableCaption: 'Arc length table',
  error: 'error',
  plotCaption: 'Errors in m against N: the total length, and the position with s = t',
  samplesValue: (n: number) => `N = ${n} samples`,
  totals: (n: number, length: string) => `N = ${n}: length ${length}`,
  errorValue: (error: string, percent: string) => `Error ${error} (${percent} % short)`,
  describe: (n: number, total: string, L: string, error: string) =>
    `${n} chords between ${n + 1} samples at equal steps of u; their total ${total} falls short of the precise length ${L} by ${error}.`,
  describeFelt: (L: string, offs: readonly (readonly [string, number])[]) =>
    `With the linear lookup the speed of s = t jumps at every table row; the precise inversion holds it at L = ${L}. The speed is off by up to ${offs.map(([p, n]) => `${p} % for N = ${n}`).join(', ')}.`,
});
