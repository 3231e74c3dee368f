import { num, points } from './kit/schema';
import { defineSlide } from './types';

export default defineSlide({
  id: 'local-vs-global',
  title: 'Global vs. Local Control',
  notes: `Does a small change affect the whole curve or just a small segment? Same seven points, two curves: on the left the one Lagrange polynomial through all of them, on the right a Catmull-Rom spline, a composite curve.

Drag any point, in either panel: both panels follow. The faint line is the curve before your drag; the thick highlighted part is where the curve moved by more than the threshold, and the readout says what fraction of the curve that is. On the left it is all of it; on the right only the segments next to the point.

Ask: you are animating a walk and fix the foot at frame 40. Which curve would you rather the animator had? (Local control: a fix stays where you make it. That is why composite curves are the rule.)`,
  params: {
    pts: points(
      [
        [-2, -0.4],
        [-1.35, 0.5],
        [-0.7, -0.2],
        [0, 0.55],
        [0.7, -0.3],
        [1.35, 0.45],
        [2, -0.2],
      ],
      { min: -2.2, max: 2.2, minLength: 7, maxLength: 7, label: 'points' },
    ),
    threshold: num(0.02, 0.005, 0.2, 0.005, 'moved more than'),
  },
});
