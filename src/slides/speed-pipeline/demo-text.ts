import { messages } from '../../i18n';

/** The words of slide `speed-pipeline`'s demo (English, the source). */
export default messages('slides/speed-pipeline/demo-text', {
  speedCurve: 'Speed curve',
  intervals: 'Table intervals N',
  profiles: { constant: 'Constant', ease: 'Ease-in/out' },
  speedCaption: 'Speed curve: t* → s*',
  tableCaption: 'Arc length table: s* → u*',
  pathCaption: 'The curve: u* → P(u*)',
  describe: (t: string, s: string, L: string, u: string, x: string, y: string) =>
    `At t* = ${t} the speed curve asks for s* = ${s} of the length ${L}; the table gives u* = ${u}; the point is P(u*) = (${x}, ${y}).`,
  scrubPoint: 'the point P: drag along the curve to set t*',
  scrubSpeed: 'cursor t* of the speed curve: drag to set t*',
  scrubTable: 'cursor s*/L of the arc-length table: drag to set t*',
});
