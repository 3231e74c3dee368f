import { points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export const MAX_PATH = 60;

export default defineSlide({
  id: 'spatial-keyframing',
  text,
  params: {
    cursor: points([[0, -0.1, 0]], {
      min: -1.2,
      max: 1.2,
      minLength: 1,
      maxLength: 1,
      label: 'cursor position',
    }),
    path: points([], {
      min: -1.2,
      max: 1.2,
      minLength: 0,
      maxLength: MAX_PATH,
      dimension: 3,
      label: 'recorded performance',
    }),
  },
});
