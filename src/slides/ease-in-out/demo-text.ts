import { messages } from '../../i18n';

/** The words of slide `ease-in-out`'s demo (English, the source). */
export default messages('slides/ease-in-out/demo-text', {
  caption: 'Spacing chart: marks at equal time steps bunch at both ends',
  plotCaption: 'Equal samples of t → arc length s for each frame',
  series: 'ease-in/ease-out s(t)',
  bullets: [
    'Assume that the motion starts and stops at the beginning and end of the motion curve',
    'Equally spaced samples in time specify arc length required for that frame',
  ],
  frames: 'Frames (equal time steps)',
  first: 'First frame',
  middle: 'Middle frame',
  firstValue: (ds: string) => `Δs = ${ds} of the path`,
  middleValue: (ds: string, times: string) => `Δs = ${ds}, ${times}× the first`,
  describe: (n: number, first: string, mid: string) =>
    `Ease-in/ease-out with ${n} frames at equal time steps: the first and last frames move only ${first} of the path, the middle frame ${mid}. The marks on the path and on the s axis bunch at both ends.`,
});
