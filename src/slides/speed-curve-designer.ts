import { points } from './kit/schema';
import { defineSlide } from './types';

export const MAX_POINTS = 8;

export default defineSlide({
  id: 'speed-curve-designer',
  title: 'Design Your Own Speed Curve',
  notes: `Beyond the lecture: any increasing s(t) from (0, 0) to (1, 1) is a speed curve. Here a monotone cubic runs through points you place, so the distance never runs backwards.

Drag the points on the s(t) plot: the marks on the path and the moving object follow at once. Add a point, make a flat stretch (the object pauses), make a steep one (it dashes). Delete a point with the button or the Delete key on a focused point. Export the curve as JSON to use it elsewhere.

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
  },
});
