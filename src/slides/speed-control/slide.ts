import { arcKeysParam } from '../kit/arc-path';
import { choice, int } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export default defineSlide({
  id: 'speed-control',
  text,
  steps: 1,
  params: {
    guess: choice('', ['', 'even', 'bunched'] as const, 'your prediction'),
    keys: arcKeysParam(),
    profile: choice('constant', ['constant', 'ease'] as const, 'speed curve'),
    marks: int(10, 4, 24, 'equal time steps'),
  },
});
