import { parabolicKnots } from '../kit/ease-knots';
import { choice } from '../kit/schema';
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
    ...parabolicKnots(),
  },
});
