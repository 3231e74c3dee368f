import { bool, int, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export const KEYS = 5;

export default defineSlide({
  id: 'keyframing',
  text,
  params: {
    inbetweens: int(3, 0, 12, 'in-betweens per interval'),
    onion: bool(true, 'onion skin'),
    keys: points(
      [
        [-1.5, -0.6],
        [-0.75, 0.45],
        [0, -0.35],
        [0.75, 0.55],
        [1.5, -0.5],
      ],
      { min: -2, max: 2, minLength: KEYS, maxLength: KEYS, label: 'key positions' },
    ),
  },
});
