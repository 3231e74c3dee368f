import { choice, int, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export const MAX_DOTS = 40;

export default defineSlide({
  id: 'path-through-points',
  text,
  params: {
    keys: points(
      [
        [-1.6, -0.6],
        [-0.9, 0.5],
        [-0.5, 0.3],
        [0.9, 0.55],
        [1.6, -0.5],
      ],
      { min: -2, max: 2, minLength: 5, maxLength: 5, label: 'points' },
    ),
    stage: choice('curve', ['curve', 'even', 'speed'], 'solution step'),
    frames: int(16, 4, MAX_DOTS - 1, 'frames'),
  },
});
