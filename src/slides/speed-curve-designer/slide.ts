import { bool, points } from '../kit/schema';
import { defineSlide } from '../types';

export const MAX_POINTS = 8;

export default defineSlide({
  id: 'speed-curve-designer',
  title: 'Design Your Own Speed Curve',
  notes: `Beyond the lecture: any increasing s(t) from (0, 0) to (1, 1) is a speed curve. Here a monotone cubic runs through points you place, so the distance never runs backwards.

Drag the points on the s(t) plot: the marks on the path and the moving object follow at once. Add a point, make a flat stretch (the object pauses), make a steep one (it dashes). Delete a point with the button or the Delete key on a focused point. Export the curve as JSON to use it elsewhere.

Pin the ends ("starts at rest", "stops at rest") to design a true ease: v(0) = 0, v(1) = 0. Pick a preset: the lecture's eases, and the names animators know (easeInOutQuad is the parabolic ease with t1 = t2 = ½, easeInOutSine is the sine ease). The race runs your curve against the sine and the parabolic ease on the same path.

Look at a(t): the monotone cubic is only C¹, so v has a corner at every point you place and a jumps there (each step labelled). More points do not smooth it: they add jumps.

Ask: what does a flat piece of s(t) mean for the object? And a steep one? (Standing still; moving fast. The slope is the velocity, shown below.)`,
  params: {
    pts: points(
      [
        [0.3, 0.08],
        [0.55, 0.55],
        [0.8, 0.85],
      ],
      { min: 0, max: 1, minLength: 0, maxLength: MAX_POINTS, label: 'speed curve points (t, s)' },
    ),
    pin0: bool(true, 'starts at rest: v(0) = 0'),
    pin1: bool(true, 'stops at rest: v(1) = 0'),
    race: bool(true, 'race against sine and parabolic'),
  },
});
