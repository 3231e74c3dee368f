import { bool, choice, num as numParam, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export default defineSlide({
  id: 'hermite-matrix',
  text,
  params: {
    p: points(
      [
        [-2, -0.6],
        [0, 0.7],
        [2, -0.5],
      ],
      { min: -3, max: 3, minLength: 3, maxLength: 3, label: 'p1, p2, p3' },
    ),
    t: points(
      [
        [1.2, 3],
        [3, 0],
        [1.5, -3],
      ],
      { min: -20, max: 20, minLength: 3, maxLength: 3, label: 'p′1, p′2, p′3' },
    ),
    // a choice of two, not a slider with two stops; old links' seg=1 / seg=2 read the same
    seg: choice('1', ['1', '2'] as const, 'segment i'),
    u: numParam(0.4, 0, 1, 0.01, 'u'),
    ticks: bool(false, 'equal-u ticks'),
  },
});
