import { bool, num as numParam, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export default defineSlide({
  id: 'linear-spline',
  text,
  params: {
    u: numParam(0.3, 0, 1, 0.01, 'u'),
    ticks: bool(false, 'equal-u ticks'),
    pts: points(
      [
        [-2, -0.8],
        [-0.6, 0.8],
        [0.7, -0.4],
        [2, 0.6],
      ],
      { min: -3, max: 3, minLength: 4, maxLength: 4, label: 'points' },
    ),
  },
});
