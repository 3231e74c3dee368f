import { choice, int, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export const KEYS = 5;
export const MAX_FRAMES = 40;

export default defineSlide({
  id: 'summary',
  text,
  params: {
    keys: points(
      [
        [-1.6, -0.45],
        [-0.8, 0.5],
        [0, -0.3],
        [0.8, 0.55],
        [1.6, -0.35],
      ],
      { min: -2, max: 2, minLength: KEYS, maxLength: KEYS, label: 'keys' },
    ),
    ease: choice('sine', ['sine', 'parabolic', 'constant'] as const, 'speed curve'),
    frames: int(16, 4, MAX_FRAMES, 'in-betweens'),
  },
});
