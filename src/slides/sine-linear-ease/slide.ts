import { choice, num } from '../kit/schema';
import { defineSlide } from '../types';
import { attemptParams } from '../kit/exercise/params';
import text from './text';

export default defineSlide({
  id: 'sine-linear-ease',
  text,
  steps: 1,
  params: {
    guess: choice('', ['', 'jumps', 'smooth'] as const, 'your prediction'),
    ...attemptParams(),
    k1: num(0.25, 0, 1, 0.01, 'k1 (end of ease-in)'),
    k2: num(0.7, 0, 1, 0.01, 'k2 (start of ease-out)', { atLeast: 'k1' }),
  },
});
