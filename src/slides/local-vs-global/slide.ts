import { choice, int, num, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export default defineSlide({
  id: 'local-vs-global',
  text,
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
