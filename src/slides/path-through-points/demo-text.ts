import { messages, num } from '../../i18n';

/** The words of slide `path-through-points`'s demo (English, the source). */
export default messages('slides/path-through-points/demo-text', {
  caption: 'Path through the points; dots are frames',
  problem: 'Problem: generate a path through points at designated times with smooth motion.',
  solution: 'Solution',
  stages: {
    curve: '1. Generate a space curve',
    even: '2. Distribute points evenly along curve',
    speed: '3. Speed control: vary points temporally',
  },
  frames: 'Frames',
  gaps: 'Gaps along the curve',
  gapsValue: (lo: number, hi: number) => `shortest ${num(lo, 3)}, longest ${num(hi, 3)}`,
  say: {
    curve: 'Equal steps in u: frames bunch up on short segments and spread out on long ones.',
    even: 'Equal steps in arc length: the frames are evenly spaced, constant speed.',
    speed: 'Ease-in/ease-out in time: frames crowd at the start and end, spread out in the middle.',
  },
  describe: (frames: number, say: string, lo: number, hi: number, length: number) =>
    `A smooth curve through 5 points with ${frames} frames marked. ${say} Gaps range from ${num(lo, 3)} to ${num(hi, 3)} along a path of length ${num(length, 2)}.`,
});
