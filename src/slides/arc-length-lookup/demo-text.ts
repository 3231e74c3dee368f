import { messages } from '../../i18n';

/** The words of slide `arc-length-lookup`'s demo (English, the source). */
export default messages('slides/arc-length-lookup/demo-text', {
  bullets: [
    'Given an arc length, find the parametric value',
    'Find the entry in the table closest to this arc length',
    'Or take the u before and after it and interpolate linearly',
  ],
  target: 's* (fraction of the length)',
  intervals: 'Table intervals N',
  lookup: 'Lookup',
  modes: { nearest: 'Nearest entry', linear: 'Interpolate linearly', newton: 'Newton–Raphson' },
  /** The same, inside a sentence ("… gives u = 0.37"). */
  modeNames: { nearest: 'nearest', linear: 'linear', newton: 'newton' },
  pathCaption: 'Rows on the curve · ring: precise s* · dot: lookup',
  tableCaption: 'Arc length table',
  step: 'Step',
  finish: 'Finish',
  restart: 'Restart',
  search: (s: string, n: number, sh: string) =>
    `Search for s* = ${s}: it lies between row 0 (s = 0) and row ${n} (s = ${sh}).`,
  below: (k: number, mid: number, sm: string, s: string, lo: number, hi: number) =>
    `Step ${k}: s at row ${mid} is ${sm} < s* = ${s}: keep rows ${lo} to ${hi}.`,
  above: (k: number, mid: number, sm: string, s: string, lo: number, hi: number) =>
    `Step ${k}: s at row ${mid} is ${sm} ≥ s* = ${s}: keep rows ${lo} to ${hi}.`,
  bracket: (lo: number, hi: number) => ` Bracket found: rows ${lo} and ${hi}`,
  interpolate: (part: string, whole: string) => `; interpolate ${part} of the ${whole} between them.`,
  takeNearer: '; take the nearer.',
  newtonFrom: (u: string, steps: readonly string[]) =>
    `; Newton from the linear u = ${u}: ${steps.join('; ')}.`,
  newtonStep: (i: number, u: string, bisect: boolean, off: string) =>
    `${i}: u = ${u} (${bisect ? 'bisect, off' : 'off'} ${off})`,
  errNearest: (u: string, offU: string, offS: string) =>
    `Nearest: u = ${u}, off by ${offU} in u, ${offS} along the curve`,
  errLinear: (u: string, offU: string, offS: string) =>
    `Linear: u = ${u}, off by ${offU} in u, ${offS} along the curve`,
  errNewton: (iterations: number, off: string) =>
    `Newton–Raphson: ${iterations} iterations from the linear u, off by ${off} along the curve`,
  describeDone: (s: string, rows: number, lo: number, hi: number, mode: string, u: string, exact: string) =>
    `Looking up s* = ${s} in a table of ${rows} rows: the search ended between rows ${lo} and ${hi}; ${mode} gives u = ${u}, the precise answer is ${exact}.`,
  describeSearching: (s: string, rows: number, k: number, lo: number, hi: number) =>
    `Looking up s* = ${s} in a table of ${rows} rows: after ${k} steps the answer lies between rows ${lo} and ${hi}.`,
  yourU: 'Your u:',
});
