import { choice, points } from '../kit/schema';
import { defineSlide } from '../types';

export default defineSlide({
  id: 'interpolation-problem',
  title: 'Interpolation',
  notes: `How do we interpolate between keys? The same six keys, two ways. On the left the result we want: a smooth path through every key. On the right a result we do not want: straight lines kink at every key (the object jerks there), and one high-degree polynomial through all keys overshoots and wiggles between them.

Drag a key in either panel: both follow, and both objects move on the same clock. Switch the undesired result between linear and the degree-5 Lagrange polynomial. Drag the last key and watch the polynomial swing at the far end too.

Ask first: which would an animator want, and what is wrong with the other? Then reveal: we need a smooth interpolation with user control. That is the rest of today's lecture.`,
  params: {
    keys: points(
      [
        [-1.7, -0.5],
        [-1.0, 0.35],
        [-0.35, 0.2],
        [0.3, -0.55],
        [1.0, 0.4],
        [1.7, 0.1],
      ],
      { min: -2, max: 2, minLength: 6, maxLength: 6, label: 'keys' },
    ),
    bad: choice('lagrange', ['linear', 'lagrange'], 'undesired interpolation'),
  },
  steps: 1,
});
