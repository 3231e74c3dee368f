import { bool, int, num, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export default defineSlide({
  id: 'catmull-rom-matrix',
  text,
  params: {
    s: num(0.5, 0, 1, 0.05, 'tension s'),
    ticks: bool(false, 'equal-u ticks'),
    k: int(16, 0, 16, 'entries of H × T(s) built'),
    p: points(
      [
        [-1.6, -0.6],
        [-0.6, 0.5],
        [0.6, -0.3],
        [1.6, 0.7],
      ],
      { min: -2, max: 2, minLength: 4, maxLength: 4, label: 'control points p1..p4' },
    ),
  },
});
