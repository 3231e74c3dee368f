import { choice, int } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export const MAX_OBJECTS = 1000;

export default defineSlide({
  id: 'pros-cons',
  text,
  params: {
    scene: choice('grass', ['grass', 'crowd'], 'scene'),
    objects: int(40, 1, MAX_OBJECTS, 'number of objects'),
    seconds: int(10, 1, 60, 'shot length (s)'),
  },
});
