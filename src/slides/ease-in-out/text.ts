import { messages } from '../../i18n';

/** What the deck shows of slide `ease-in-out` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/ease-in-out/text', {
  title: 'Ease-in Ease-out Curve',
  notes: `Now assume the motion starts and stops at rest, at the beginning and end of the motion curve. The speed curve s(t) is flat at both ends.

Read the plot the way the computer does: take equally spaced samples in time (the vertical lines), go up to the curve, across to the s axis: that is the arc length required for that frame. The marks on the s axis and on the path bunch at both ends. Change the number of frames.

Ask: which frame moves farthest? (The middle one.) And what has to be true of the slope of s(t) at t = 0 and t = 1? (Zero: the object is at rest.)`,
});
