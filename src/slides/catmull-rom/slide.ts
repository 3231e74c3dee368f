import { bool, choice, int, num, points } from '../kit/schema';
import { defineSlide } from '../types';
import { attemptParams } from '../kit/exercise/params';
import text from './text';

export const N = 6;

export default defineSlide({
  id: 'catmull-rom',
  text,
  steps: 1,
  params: {
    ...attemptParams(),
    p: points(
      [
        [-1.9, -0.5],
        [-1.2, 0.6],
        [-0.4, -0.3],
        [0.4, 0.7],
        [1.2, -0.4],
        [1.9, 0.5],
      ],
      { min: -2.2, max: 2.2, minLength: N, maxLength: N, label: 'control points p1..p6' },
    ),
    s: num(0.5, 0, 1, 0.05, 'tension s'),
    ticks: bool(false, 'equal-u ticks'),
    guess: choice('', ['', 'smooth', 'corners', 'stops'] as const, 'your prediction'),
    seg: int(3, 1, N - 1, 'segment'),
    ends: choice('extrapolate', ['extrapolate', 'extra points'] as const, 'end tangents'),
    extra: points(
      [
        [-2.1, -1.1],
        [2.1, -0.6],
      ],
      { min: -2.2, max: 2.2, minLength: 2, maxLength: 2, label: 'extra points p0, p7' },
    ),
  },
});
