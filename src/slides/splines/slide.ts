import { bool, num, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export default defineSlide({
  id: 'splines',
  text,
  params: {
    pts: points(
      [
        [-2.1, -0.6],
        [-1.1, 0.6],
        [0, -0.2],
        [1.1, 0.8],
        [2.1, -0.5],
      ],
      { min: -3, max: 3, minLength: 5, maxLength: 5, label: 'control points' },
    ),
    tension: num(0.5, 0, 1.5, 0.05, 'Catmull-Rom tension s'),
    ticks: bool(false, 'equal-u ticks'),
    dt: points([[0, 0]], { min: -20, max: 20, minLength: 1, maxLength: 1, label: 'tangent change at p3' }),
  },
});
