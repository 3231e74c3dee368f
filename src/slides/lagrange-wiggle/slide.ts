import { choice, int } from '../kit/schema';
import { defineSlide } from '../types';
import { attemptParams } from '../kit/exercise/params';
import text from './text';

export default defineSlide({
  id: 'lagrange-wiggle',
  text,
  params: {
    ...attemptParams(),
    degree: int(8, 2, 12, 'polynomial degree n'),
    guess: choice('', ['', 'ends', 'peak', 'flank'] as const, 'your prediction'),
  },
  steps: 1,
});
