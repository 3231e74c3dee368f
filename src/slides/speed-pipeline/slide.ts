import { arcKeysParam } from '../kit/arc-path';
import { choice, int } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export default defineSlide({
  id: 'speed-pipeline',
  text,
  params: {
    keys: arcKeysParam(),
    profile: choice('ease', ['constant', 'ease'] as const, 'speed curve'),
    n: int(20, 2, 200, 'table intervals N'),
  },
});
