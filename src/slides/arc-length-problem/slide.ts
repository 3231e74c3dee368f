import { arcKeysParam } from '../kit/arc-path';
import { choice, num as numParam } from '../kit/schema';
import { defineSlide } from '../types';
import { attemptParams } from '../kit/exercise/params';
import text from './text';

export default defineSlide({
  id: 'arc-length-problem',
  text,
  params: {
    ...attemptParams(),
    keys: arcKeysParam(),
    problem: choice('length', ['length', 'inverse'] as const, 'problem'),
    u1: numParam(0.2, 0, 1, 0.01, 'u1'),
    u2: numParam(0.7, 0, 1, 0.01, 'u2'),
    s: numParam(1.5, 0, 8, 0.01, 's'),
  },
});
