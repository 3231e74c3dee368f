import { EXERCISES } from '../kit/exercise/catalogue';
import { choice, int } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export default defineSlide({
  id: 'exercises',
  text,
  params: {
    show: choice('all', ['all', 'open', 'solved'] as const, 'which exercises'),
    at: int(1, 1, EXERCISES.length, 'exercise pointed at'),
  },
});
