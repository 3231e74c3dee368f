import { arcKeysParam } from '../kit/arc-path';
import { int } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export default defineSlide({
  id: 'now-what',
  text,
  params: {
    keys: arcKeysParam(),
    marks: int(12, 4, 24, 'equal time steps'),
  },
});
