import { points } from '../kit/schema';
import { defineSlide } from '../types';
import { attemptParams } from '../kit/exercise/params';
import text from './text';

export default defineSlide({
  id: 'lagrange',
  text,
  params: {
    ...attemptParams(),
    pts: points(
      [
        [0.6, 0.4],
        [2, 2.2],
        [3.4, 0.8],
      ],
      { min: -2, max: 4, minLength: 3, maxLength: 3, label: 'control points (u, x)' },
    ),
  },
});
