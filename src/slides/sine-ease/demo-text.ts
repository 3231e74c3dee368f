import { messages } from '../../i18n';

/** The words of slide `sine-ease`'s demo (English, the source). */
export default messages('slides/sine-ease/demo-text', {
  /** A sketch's grade, by its RMS error as a fraction of the peak π/2 (sketchGrade). */
  grades: {
    close: 'close: that is the hump',
    shape: 'the shape is there',
    far: 'far off: look at the slope of s(t)',
  },
  caption: 'Spacing chart of the sine ease',
  vCaption: 'v(t): sketch it',
  aCaption: 'a(t): two jumps',
  yourV: (t: number) => `your v at t = ${t}`,
  sinCaption: 'sin(α), −π/2 ≤ α ≤ π/2',
  now: 'Now',
  frames: 'Frames (equal time steps)',
  peaks: 'Peaks',
  question: 'Sketch v(t) = ds/dt first: drag the five points on the v plot.',
  untouched: 'Untouched (v = 1, constant speed): ',
  rms: (untouched: string, rms: string, percent: string, grade: string) =>
    `${untouched}RMS error ${rms} = ${percent} % of the peak π/2: ${grade}.`,
  note: 'a(t), the slope of v, jumps 0 → π²/2 ≈ 4.93 at t = 0.',
  vOverSketch: 'v(t) over your sketch (grey)',
  describeSketch: (values: readonly (readonly [string, number])[], shown: boolean) =>
    `Your sketch of v(t): ${values.map(([v, t]) => `${v} at t = ${t}`).join(', ')}${shown ? '; the real v(t) = π/2 sin(tπ) rises from 0 to π/2 at t = 0.5 and back to 0.' : '.'}`,
  describe: (n: number) =>
    `Sine ease-in/ease-out with ${n} frames: marks bunch at both ends of the path. Velocity rises from 0 to π/2 ≈ 1.57 at t = 0.5 and falls back to 0; acceleration is largest, ±4.93, at the very start and end.`,
  describeSin:
    'The sine between −π/2 and π/2 rises from −1 to 1; the cursor shows α = tπ − π/2 for the current time.',
  scrubSin: 'cursor of sin(α) at α = tπ − π/2: drag to set t',
});
