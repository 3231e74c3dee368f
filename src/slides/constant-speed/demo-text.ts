import { messages } from '../../i18n';

/** The words of slide `constant-speed`'s demo (English, the source). */
export default messages('slides/constant-speed/demo-text', {
  caption: 'Marks at equal time steps are equally spaced',
  bullets: ['Moving at 1 m/s if meters and seconds are the units', 'Too simple to be what we want'],
  frames: 'Frames (equal time steps)',
  units: 'Units',
  stepPerFrame: 'Step per frame',
  jumpAt0: 'Velocity jump at t = 0',
  question: 'What does a real object feel at t = 0?',
  prediction: 'Your prediction',
  guesses: { nothing: 'Nothing: the speed is constant', jolt: 'A jolt' },
  right: 'Right: ',
  no: 'No: ',
  answer:
    'v jumps from 0 to 1 in no time: an infinite acceleration, a jolt at the start and again at the stop. This is why the lecture calls it too simple.',
  unitsValue: (L: string) =>
    `v = 1 path per unit t; with s in m and t in s, 1 m/s: this ${L} m path takes ${L} s`,
  stepValue: (n: number, ds: string, m: string) => `Δs = 1/${n} = ${ds} of the path (${m} m) every frame`,
  jumpValue: (v: string) => `0 → ${v} instantly: an abrupt start and stop`,
  describe: (L: string, n: number, m: string) =>
    `Constant speed along a ${L} m path: ${n} frames, each moving the same ${m} m. The velocity steps from 0 to 1 at t = 0 and back to 0 at t = 1, so the object starts and stops abruptly.`,
});
