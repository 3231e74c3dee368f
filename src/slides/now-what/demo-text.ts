import { messages } from '../../i18n';

/** The words of slide `now-what`'s demo (English, the source). */
export default messages('slides/now-what/demo-text', {
  names: { uniformU: 'Uniform u', uniformS: 'Constant speed', ease: 'Ease-in/ease-out' },
  /** The same, inside a sentence. */
  lower: { uniformU: 'uniform u', uniformS: 'constant speed', ease: 'ease-in/ease-out' },
  bullets: [
    'We have key frames or points',
    'We have a way to specify the space curve',
    'Now we need to specify velocity to traverse the curve',
  ],
  marks: 'Dots at equal steps Δt',
  tag: (rule: string, percent: number) => `${rule}: ${percent} % of the path`,
  covered: (name: string, percent: number) => `${name} has covered ${percent} %`,
  describe: (t: string, said: readonly string[]) =>
    `At t = ${t} on the same curve: ${said.join('; ')} of the path.`,
  scrub: (name: string) => `${name} object: drag along the path to set t`,
});
