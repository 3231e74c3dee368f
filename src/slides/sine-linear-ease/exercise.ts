import { peakVelocity, sineLinearEase } from '../../math';
import { fmt, verdict, type ExerciseLogic } from '../kit/exercise/types';

/** sine-linear-ease: peak velocity ≤ 1.1 with ease-in and ease-out each at least 0.1 long. */
export const PEAK_V = 1.1;
export const MIN_EASE = 0.1;
export const peakVelocityLimit: ExerciseLogic<{ k1: number; k2: number }> = {
  id: 'peak-velocity',
  check({ k1, k2 }) {
    const v = peakVelocity(sineLinearEase(k1, k2));
    const out = 1 - k2;
    if (k1 < MIN_EASE - 1e-9 || out < MIN_EASE - 1e-9)
      return verdict(
        false,
        `The ease-in lasts ${fmt(k1, 2)} and the ease-out ${fmt(out, 2)}: each must last at least ${MIN_EASE}.`,
      );
    return v <= PEAK_V + 1e-9
      ? verdict(
          true,
          `Peak velocity ${fmt(v)} ≤ ${PEAK_V}: a long cruise at constant speed keeps the peak low.`,
        )
      : verdict(
          false,
          `Peak velocity ${fmt(v)} > ${PEAK_V}: the sine phases cover too little distance, so the cruise must go faster.`,
        );
  },
  solution: () => ({ k1: MIN_EASE, k2: 1 - MIN_EASE }),
};
