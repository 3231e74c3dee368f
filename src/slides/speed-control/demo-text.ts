import { messages } from '../../i18n';

/** The words of slide `speed-control`'s demo (English, the source). */
export default messages('slides/speed-control/demo-text', {
  bullets: [
    'Maps parameters such as time to arc length',
    'Simplest form is constant velocity along the path',
    's is the arc length along the space curve; t is time',
  ],
  speedCurve: 'Speed curve',
  profiles: { constant: 'Constant velocity', ease: 'Ease-in/ease-out' },
  marks: 'Dots at equal steps Δt',
  now: 'Now',
  question: 'With ease-in/out, how are the dots spread?',
  prediction: 'Your prediction',
  guesses: { even: 'Evenly, as for constant velocity', bunched: 'Bunched at both ends' },
  right: 'Right: ',
  no: 'No: ',
  answer: 'bunched at both ends, where s(t) is flat (slow).',
  pathCaption: 'The path: arc length s',
  plotCaption: 'Distance–time plot s(t)',
  nowValue: (t: string, s: string, L: string) => `t = ${t} → s = ${s} of L = ${L}`,
  describe: (t: string, s: string, L: string, percent: number, constant: boolean) =>
    `At time t = ${t} the point has travelled s = ${s} of the path's ${L} (${percent} %), ${constant ? 'at constant velocity' : 'easing in and out'}.`,
});
