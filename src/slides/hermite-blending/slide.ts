import { bool, num as numParam, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export default defineSlide({
  id: 'hermite-blending',
  text,
  params: {
    u: numParam(0.35, 0, 1, 0.01, 'u'),
    ticks: bool(false, 'equal-u ticks'),
    p: points(
      [
        [-1.6, -0.9],
        [1.7, -0.3],
      ],
      { min: -3, max: 3, minLength: 2, maxLength: 2, label: 'p1, p2' },
    ),
    t: points(
      [
        [1.5, 4.2],
        [1.8, -3.6],
      ],
      { min: -20, max: 20, minLength: 2, maxLength: 2, label: 'p′1, p′2' },
    ),
  },
});
