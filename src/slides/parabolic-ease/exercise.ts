import { parabolicEase } from '../../math';
import { fmt, verdict, type ExerciseLogic } from '../kit/exercise/types';

/** parabolic-ease: a quick stop, deceleration D = 2A to 1 %. */
export const RATIO_TOLERANCE = 0.02;
export const decelTwice: ExerciseLogic<{ t1: number; t2: number }> = {
  id: 'decel-twice',
  check({ t1, t2 }) {
    if (t1 <= 0 || t2 >= 1)
      return verdict(false, 'With t1 = 0 or t2 = 1 one phase is instantaneous: A or D is infinite.');
    const e = parabolicEase(t1, t2);
    const r = e.D / e.A;
    return Math.abs(r - 2) <= RATIO_TOLERANCE
      ? verdict(
          true,
          `A = ${fmt(e.A)}, D = ${fmt(e.D)}: D/A = ${fmt(r)}, since A·t1 = D·(1 − t2) = v0 means D/A = t1/(1 − t2).`,
        )
      : verdict(
          false,
          `A = ${fmt(e.A)}, D = ${fmt(e.D)}: D/A = ${fmt(r)}, not 2 (allowed ±${RATIO_TOLERANCE}).`,
        );
  },
  // D/A = t1/(1 − t2) = 2: keep t1 (even hundredths, so t2 is on the slider's grid), t2 = 1 − t1/2
  solution({ t1 }) {
    const a = Math.min(0.66, Math.max(0.1, Math.round(t1 * 50) / 50)); // t1 ≤ t2 = 1 − t1/2 needs t1 ≤ 2/3
    return { t1: a, t2: Math.round((1 - a / 2) * 100) / 100 };
  },
};
