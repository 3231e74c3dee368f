import { arcKeysParam } from '../kit/arc-path';
import { int } from '../kit/schema';
import { defineSlide } from '../types';
import { attemptParams } from '../kit/exercise/params';

export const MAX_N = 1024;
/** The slider's stops: N from 2 to 1024, roughly evenly spaced on a log scale. */
export const SAMPLE_STOPS = [
  2, 3, 4, 5, 6, 8, 10, 12, 16, 20, 25, 32, 40, 50, 64, 80, 100, 128, 160, 200, 256, 320, 400, 512, 640, 800,
  1024,
] as const;

export default defineSlide({
  id: 'arc-length-table',
  title: 'Finite Differences',
  notes: `Since the integral has no closed form, we approximate it: sample the curve at small intervals of the parameter, compute the distance between samples, and build a table of arc length for the curve. Each row is u and the sum of chord lengths up to it.

The straight pieces on the curve are the chords the table adds up; the table beside it is the real table, rows at u = 0, 0.1, 0.2 … for N = 10. Drag a key and the rows change. Slide N: the chords hug the curve more closely and the table's total approaches the precise length. The plot below shows, against N on log–log axes, the total length's error and where the error is felt: how far off the position of s = t lands with the linear lookup (6 cm at N = 10 on this 4.76 m path), and after one Newton–Raphson step from it (4 mm, and falling twice as steeply). The speed plot beside is exact (|P′| · du/ds · L, no difference quotient): its jumps are the table's.

Ask: the error line has slope −2. What does that mean if we double N? (The error drops four times: chords are second-order accurate. The chord sum is always a little short of the true length.)`,
  params: {
    ...attemptParams(),
    keys: arcKeysParam(),
    n: int(10, 2, MAX_N, 'samples N'),
  },
});
