import { choice, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export const ASPECTS = ['interpolation', 'complexity', 'continuity', 'local'] as const;

export default defineSlide({
  id: 'choosing-a-curve',
  text,
  steps: 1,
  params: {
    guess: choice('', ['', 'both', 'lagrange', 'neither'] as const, 'your prediction'),
    aspect: choice('interpolation', ASPECTS, 'aspect'),
    pts: points(
      [
        [-2, -0.5],
        [-1.4, 0.7],
        [-0.7, 0.6],
        [0, -0.2],
        [0.7, -0.6],
        [1.4, 0.5],
        [2, 0.2],
      ],
      { min: -2.2, max: 2.2, minLength: 7, maxLength: 7, label: 'points' },
    ),
  },
});
