import { bool, int, num, points } from '../kit/schema';
import { defineSlide } from '../types';
import { attemptParams } from '../kit/exercise/params';
import text from './text';

export default defineSlide({
  id: 'bezier',
  text,
  params: {
    ...attemptParams(),
    p: points(
      [
        [-1.5, -0.7],
        [-0.9, 0.8],
        [0.7, 0.9],
        [1.5, -0.5],
      ],
      { min: -2, max: 2, minLength: 4, maxLength: 4, label: 'control points p1..p4' },
    ),
    u: num(0.5, 0, 1, 0.01, 'u'),
    casteljau: bool(true, 'show de Casteljau construction'),
    ticks: bool(false, 'equal-u ticks'),
    k: int(16, 0, 16, 'entries of H × C built'),
  },
});
