import { bool, choice, points } from '../kit/schema';
import { defineSlide } from '../types';
import { attemptParams } from '../kit/exercise/params';
import text from './text';

export default defineSlide({
  id: 'hermite',
  text,
  params: {
    ...attemptParams(),
    p: points(
      [
        [-1.6, -0.7],
        [1.6, 0.6],
      ],
      { min: -3, max: 3, minLength: 2, maxLength: 2, label: 'p1, p2' },
    ),
    t: points(
      [
        [1.5, 3.6],
        [2.1, -2.7],
      ],
      { min: -20, max: 20, minLength: 2, maxLength: 2, label: 'P′(0), P′(1)' },
    ),
    component: choice('x', ['x', 'y'] as const, 'component'),
    ticks: bool(false, 'equal-u ticks'),
  },
});
