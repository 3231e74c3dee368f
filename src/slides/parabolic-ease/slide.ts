import { choice, num } from '../kit/schema';
import { defineSlide } from '../types';
import { attemptParams } from '../kit/exercise/params';
import text from './text';

export default defineSlide({
  id: 'parabolic-ease',
  text,
  steps: 1,
  params: {
    guess: choice('', ['', 'two', 'four', 'none'] as const, 'your prediction'),
    ...attemptParams(),
    t1: num(0.3, 0, 1, 0.01, 't1 (end of acceleration)'),
    t2: num(0.7, 0, 1, 0.01, 't2 (start of deceleration)', { atLeast: 't1' }),
  },
});
