import { num, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

/** Half the size of the box the curve lives in (world units). */
export const R = 1;

export default defineSlide({
  id: 'space-curve',
  text,
  params: {
    u: num(0.35, 0, 1, 0.005, 'u'),
    keys: points(
      [
        [-0.9, -0.6, -0.5],
        [-0.4, 0.5, 0.6],
        [0.2, -0.2, 0.7],
        [0.6, 0.7, -0.1],
        [0.1, -0.2, -0.8],
        [0.85, -0.5, -0.3],
      ],
      { min: -R, max: R, minLength: 6, maxLength: 6, label: 'control points (x, y, z)' },
    ),
  },
});
