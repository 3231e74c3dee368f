import { parabolicKnots } from '../kit/ease-knots';
import { choice } from '../kit/schema';
import { defineSlide } from '../types';
import { orderParams } from '../kit/exercise/params';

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
  title: 'Sine vs Parabolic Ease',
  notes: `The same path, two speed curves, one clock: the sine ease on top, the parabolic ease below. Both start and stop at rest and both cover the whole path in the same time.

Predict first: the two objects look alike, so how far apart do they get? (Under 5 %: at most 1.3 % of the path at t = 0.36 with the defaults. The gap plot appears with the answer.)

Play it and watch the two objects: they are never far apart, yet the plots differ. The parabolic one accelerates at a constant rate and cruises; the sine one never cruises. Read the peaks: with t1 = 0.3, t2 = 0.7 the parabolic ease has the lower top speed and the lower peak acceleration. Drag t1 and t2 to make the cruise short or the ramps steep and see which measure the sine wins.

Ask: for which t1, t2 does the parabolic ease reach exactly the sine's top speed π/2? (v0 = 2/(1 + t2 − t1) = π/2 when t2 − t1 = 4/π − 1 ≈ 0.27.)`,
  steps: 1,
  params: {
    guess: choice('', ['', 'small', 'tenth', 'quarter'] as const, 'your prediction'),
    ...orderParams(),
    ...parabolicKnots('parabolic'),
  },
});
