import { bool, choice, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export const N = 6;
export const SCHEMES = ['linear', 'catmullRom', 'natural'] as const;

export default defineSlide({
  id: 'composite-segments',
  text,
  params: {
    scheme: choice('catmullRom', SCHEMES, 'scheme'),
    ticks: bool(false, 'equal-u ticks'),
    pts: points(
      [
        [-2, -0.5],
        [-1.2, 0.6],
        [-0.3, -0.1],
        [0.5, 0.7],
        [1.3, -0.45],
        [2, 0.35],
      ],
      { min: -2.2, max: 2.2, minLength: N, maxLength: N, label: 'points' },
    ),
  },
});
