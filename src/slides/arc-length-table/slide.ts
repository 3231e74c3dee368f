import { arcKeysParam } from '../kit/arc-path';
import { int } from '../kit/schema';
import { defineSlide } from '../types';
import { attemptParams } from '../kit/exercise/params';
import text from './text';

export const MAX_N = 1024;
/** The slider's stops: N from 2 to 1024, roughly evenly spaced on a log scale. */
export const SAMPLE_STOPS = [
  2, 3, 4, 5, 6, 8, 10, 12, 16, 20, 25, 32, 40, 50, 64, 80, 100, 128, 160, 200, 256, 320, 400, 512, 640, 800,
  1024,
] as const;

export default defineSlide({
  id: 'arc-length-table',
  text,
  params: {
    ...attemptParams(),
    keys: arcKeysParam(),
    n: int(10, 2, MAX_N, 'samples N'),
  },
});
