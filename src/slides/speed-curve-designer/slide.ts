import { bool, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export const MAX_POINTS = 8;

export default defineSlide({
  id: 'speed-curve-designer',
  text,
  params: {
    pts: points(
      [
        [0.3, 0.08],
        [0.55, 0.55],
        [0.8, 0.85],
      ],
      { min: 0, max: 1, minLength: 0, maxLength: MAX_POINTS, label: 'speed curve points (t, s)' },
    ),
    pin0: bool(true, 'starts at rest: v(0) = 0'),
    pin1: bool(true, 'stops at rest: v(1) = 0'),
    race: bool(true, 'race against sine and parabolic'),
  },
});
