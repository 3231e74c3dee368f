import { arcKeysParam } from '../kit/arc-path';
import { int } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export default defineSlide({
  id: 'non-uniform-parameterization',
  text,
  params: {
    keys: arcKeysParam(),
    steps: int(10, 4, 24, 'equal time steps'),
  },
  steps: 1,
});
