import { choice, int, num, points } from '../kit/schema';
import { defineSlide } from '../types';

export default defineSlide({
  id: 'local-vs-global',
  title: 'Global vs. Local Control',
  notes: `Does a small change affect the whole curve or just a small segment? Same seven points, two curves: on the left the one Lagrange polynomial through all of them, on the right a Catmull-Rom spline, a composite curve.

Drag any point, in either panel: both panels follow. The faint line is the curve before your drag; the thick highlighted part is where the curve moved by more than the threshold, and the readout says what fraction of the curve that is. On the left it is all of it; on the right only the segments next to the point.

The question on screen first (predict, then reveal with → or the button): drag p3, which part of each curve moves? The answer draws each point's weight over u under the panels: P(u) = Σ wᵢ(u) pᵢ, so where p3's weight is zero the curve cannot move. Lagrange's weight spans the whole curve; Catmull-Rom's is exactly zero outside the four segments around the point. Move the weight slider to see the other points.

Ask: you are animating a walk and fix the foot at frame 40. Which curve would you rather the animator had? (Local control: a fix stays where you make it. That is why composite curves are the rule.)`,
  steps: 1,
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
    focus: int(3, 1, 7, 'point whose weight is drawn'),
    guess: choice('', ['', 'all', 'near', 'split'] as const, 'your prediction'),
  },
});
