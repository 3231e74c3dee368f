import { bool, choice, points } from '../kit/schema';
import { defineSlide } from '../types';
import { attemptParams } from '../kit/exercise/params';
import text from './text';

export default defineSlide({
  id: 'bezier-composite',
  text,
  steps: 1,
  params: {
    ...attemptParams(),
    p: points(
      [
        [-1.8, -0.6],
        [-1.5, 0.5],
        [-0.6, 0.7],
        [0, 0],
        [0.6, -0.7],
        [1.3, -0.6],
        [1.8, 0.5],
      ],
      { min: -2, max: 2, minLength: 7, maxLength: 7, label: 'control points p1..p7' },
    ),
    joint: choice('free', ['free', 'collinear', 'mirrored'] as const, 'joint handles'),
    ticks: bool(true, 'equal-u ticks'),
    guess: choice('', ['', 'anywhere', 'collinear', 'mirrored'] as const, 'your prediction'),
  },
});
