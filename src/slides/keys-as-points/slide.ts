import { POSE_RANGE } from '../kit/avars';
import { choice, int, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export const AXES = ['x', 'y', 't1', 't2', 't3'] as const;

export default defineSlide({
  id: 'keys-as-points',
  text,
  params: {
    keys: points(
      [
        [-0.6, 0, 60, -40, -30],
        [-0.2, 0.25, 15, 55, 45],
        [0.3, -0.1, -35, 85, -60],
        [0.6, 0.15, 100, -90, 30],
      ],
      { ...POSE_RANGE, minLength: 4, maxLength: 4, label: 'key poses (root x, root y, θ1, θ2, θ3)' },
    ),
    sel: int(0, 0, 3, 'key being edited'),
    ax: choice('t1', AXES, 'x axis avar'),
    ay: choice('t2', AXES, 'y axis avar'),
    az: choice('t3', AXES, 'z axis avar'),
  },
});
