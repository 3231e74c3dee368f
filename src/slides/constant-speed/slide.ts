import { choice, int } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export default defineSlide({
  id: 'constant-speed',
  text,
  steps: 1,
  params: {
    guess: choice('', ['', 'nothing', 'jolt'] as const, 'your prediction'),
    frames: int(16, 4, 40, 'frames'),
  },
});
