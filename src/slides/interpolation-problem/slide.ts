import { choice, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export default defineSlide({
  id: 'interpolation-problem',
  text,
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
