import { points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export default defineSlide({
  id: 'title',
  text,
  params: {
    keys: points(
      [
        [-1.6, -0.45],
        [-0.8, 0.55],
        [0, -0.25],
        [0.8, 0.6],
        [1.6, -0.35],
      ],
      { min: -2, max: 2, minLength: 5, maxLength: 5, label: 'keys' },
    ),
  },
});
