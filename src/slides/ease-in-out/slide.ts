import { int } from '../kit/schema';
import { defineSlide } from '../types';

export const MAX_FRAMES = 40;

export default defineSlide({
  id: 'ease-in-out',
  title: 'Ease-in Ease-out Curve',
  notes: `Now assume the motion starts and stops at rest, at the beginning and end of the motion curve. The speed curve s(t) is flat at both ends.

Read the plot the way the computer does: take equally spaced samples in time (the vertical lines), go up to the curve, across to the s axis: that is the arc length required for that frame. The marks on the s axis and on the path bunch at both ends. Change the number of frames.

Ask: which frame moves farthest? (The middle one.) And what has to be true of the slope of s(t) at t = 0 and t = 1? (Zero: the object is at rest.)`,
  params: {
    frames: int(12, 4, MAX_FRAMES, 'frames'),
  },
});
