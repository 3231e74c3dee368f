import { messages } from '../../i18n';

/** The words of slide `procedures`'s demo (English, the source). */
export default messages('slides/procedures/demo-text', {
  caption: 'Keys (dark), in-betweens (faint), the hand’s path',
  pickKey: '1. Specify the key frames: pick a key',
  interp: '2. Type of interpolation',
  interpLabels: {
    linear: 'linear',
    catmullRom: 'Catmull-Rom',
    hermite: 'Hermite, flat tangents',
    bezier: 'Bézier',
  },
  speed: '3. Speed profile',
  speedLabels: { constant: 'constant velocity', ease: 'ease-in/out' },
  inbetweens: '4. The computer generates in-betweens per interval',
  keyLegend: (n: number) => `Key ${n}: root position x, y and joint angles (forward kinematics)`,
  names: {
    linear: 'linear interpolation: the hand’s path has corners at the keys',
    catmullRom: 'Catmull-Rom interpolation: a smooth path through every key',
    hermite: 'Hermite interpolation with flat tangents: the arm stops at every key',
    bezier: 'a Bézier curve: it passes through keys 1 and 4, keys 2 and 3 only pull it',
  },
  notes: {
    linear: 'Linear: straight lines between the keys in pose space; the hand’s path has corners at the keys.',
    catmullRom: 'Catmull-Rom: a smooth curve through every key.',
    hermite: 'Hermite with flat tangents: through every key, and the arm stops at each one.',
    bezier:
      'Bézier approximates, it does not interpolate: it passes through keys 1 and 4 only; keys 2 and 3 are control points that pull the curve, so the arm never takes those poses.',
  },
  describe: (key: number, name: string, ease: boolean, frames: number) =>
    `Four keys of a planar arm, key ${key} being edited; ${name}; ${ease ? 'ease-in/out, so the in-betweens crowd together near the start and end' : 'constant velocity, so the in-betweens are evenly spaced in pose space'}; ${frames} frames in all.`,
});
