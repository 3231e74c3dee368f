import { POSE_RANGE } from '../kit/avars';
import { choice, int, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export const INTERPS = ['linear', 'catmullRom', 'hermite', 'bezier'] as const;
export const MAX_INB = 12;

export default defineSlide({
  id: 'procedures',
  text,
  params: {
    keys: points(
      [
        [-0.9, -0.5, 100, -20, -10],
        [-0.3, -0.35, 40, 50, 30],
        [0.3, -0.5, 120, 20, 40],
        [0.9, -0.35, 60, -50, -20],
      ],
      { ...POSE_RANGE, minLength: 4, maxLength: 4, label: 'key poses (root x, root y, θ1, θ2, θ3)' },
    ),
    sel: int(1, 0, 3, 'key being edited'),
    interp: choice('catmullRom', INTERPS, 'interpolation'),
    speed: choice('constant', ['constant', 'ease'], 'speed profile'),
    inbetweens: int(4, 0, MAX_INB, 'in-betweens per interval'),
  },
});
