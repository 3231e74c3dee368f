import { messages } from '../../i18n';

/** The words of slide `speed-curve-designer`'s demo (English, the source). */
export default messages('slides/speed-curve-designer/demo-text', {
  caption: 'Your speed curve on the path (race: sine, parabolic)',
  lanes: { sine: 'sine', parabolic: 'parabolic', yours: 'yours' },
  sCaption: 's(t): drag the points',
  vCaption: 'v(t) = ds/dt',
  aCaption: 'a(t): a jump at every point',
  note: 'A monotone cubic through your points: t and s only increase, so the object never goes back.',
  preset: 'Preset',
  choose: 'choose…',
  /** What each preset is (math's PRESETS, by name). */
  presets: {
    constant: 's = t: constant speed',
    sine: 'the sine ease',
    'sine+linear': 'sine + linear, k1 = 0.25, k2 = 0.75',
    parabolic: 'parabolic, t1 = 0.3, t2 = 0.7',
    easeInQuad: 's = t²: parabolic with t1 = t2 = 1',
    easeOutQuad: 's = 1 − (1 − t)²: parabolic with t1 = t2 = 0',
    easeInOutQuad: 'parabolic with t1 = t2 = ½',
    easeInOutSine: 'the sine ease, by its library name',
    easeInCubic: 's = t³',
    easeOutCubic: 's = 1 − (1 − t)³',
    easeInOutCubic: '4t³, then mirrored',
    smoothstep: '3t² − 2t³ (cubic Hermite)',
  },
  /** The lecture's own presets by name (the others keep their library names, easeInQuad …). */
  presetNames: { constant: 'constant', sine: 'sine', 'sine+linear': 'sine+linear', parabolic: 'parabolic' },
  presetOption: (name: string, note: string) => `${name}: ${note}`,
  startsAtRest: 'starts at rest',
  stopsAtRest: 'stops at rest',
  race: 'race',
  addPoint: 'Add point',
  deleteLast: 'Delete last point',
  download: 'Download speed-curve.json',
  jsonLabel: 'JSON (select and copy if downloads are blocked)',
  peaks: 'Peaks',
  raceOut: 'Race',
  point: (n: number) => `point ${n}`,
  pointAt: (n: number, t: string, s: string) => `point ${n} at t = ${t}, s = ${s}`,
  raceValue: (t: string, mine: string, sine: string, parabolic: string) =>
    `at t = ${t}: yours s = ${mine}, sine ${sine}, parabolic ${parabolic}`,
  kinks: (points: number, n: number, largest: string) =>
    `The cubic pieces meet with equal slope but not equal curvature: v has a corner at each of your ${points} points, so a jumps there ${n} time${n > 1 ? 's' : ''} (largest ${largest}).`,
  noKinks: 'No inner points: one cubic piece, no corner in v.',
  describeAccel: (jumps: number, n: number, peak: string) =>
    `Acceleration of your curve: ${jumps} jumps, ${n} of them at your points where the cubic pieces meet. Peak |a| ${peak}.`,
  peaksValue: (v: string, a: string, v0: string, v1: string) =>
    `v = ${v}, |a| = ${a}; v(0) = ${v0}, v(1) = ${v1}`,
  describe: (list: string, peak: string, atRest: boolean) =>
    `A monotone speed curve from (0, 0) to (1, 1)${list ? ` through ${list}` : ', a straight line'}. Peak velocity ${peak}${atRest ? '; it starts at rest' : ''}.`,
  /** The runners' objects, as sliders of the clock. */
  scrubNames: ['sine', 'parabolic', 'your'],
});
