import { parabolicKnots } from '../kit/ease-knots';
import { choice } from '../kit/schema';
import { defineSlide } from '../types';
import { orderParams } from '../kit/exercise/params';
import text from './text';

/** The prediction's options: how far apart the two objects get, as a fraction of the path. */
export const GAP_ANSWERS: Record<string, string> = {
  small: 'under 5 %',
  tenth: 'about 10 %',
  quarter: 'about 25 %',
};
/** Which option a largest gap (fraction of the path) answers: the nearest of 0, 0.1, 0.25 below 5 %, 17.5 %. */
export function gapAnswer(gap: number): 'small' | 'tenth' | 'quarter' {
  return gap < 0.05 ? 'small' : gap < 0.175 ? 'tenth' : 'quarter';
}

export default defineSlide({
  id: 'sine-vs-parabolic',
  text,
  steps: 1,
  params: {
    guess: choice('', ['', 'small', 'tenth', 'quarter'] as const, 'your prediction'),
    ...orderParams(),
    ...parabolicKnots('parabolic'),
  },
});
