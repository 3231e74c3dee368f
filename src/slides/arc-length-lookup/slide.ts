import { arcKeysParam } from '../kit/arc-path';
import { choice, int, num as numParam } from '../kit/schema';
import { defineSlide } from '../types';
import { answerParams } from '../kit/exercise/params';
import text from './text';

/** Most probes a search over ≤ 40 rows can take (⌈log2 40⌉ + 1 = 7); the param allows more and is clamped. */
const MAX_PROBE = 12;

export default defineSlide({
  id: 'arc-length-lookup',
  text,
  params: {
    ...answerParams(),
    keys: arcKeysParam(),
    target: numParam(0.37, 0, 1, 0.01, 's* as a fraction of the length'),
    mode: choice('linear', ['nearest', 'linear', 'newton'] as const, 'lookup'),
    n: int(10, 2, 40, 'table rows N'),
    probe: int(0, 0, MAX_PROBE, 'search step'),
  },
  steps: 1,
});
