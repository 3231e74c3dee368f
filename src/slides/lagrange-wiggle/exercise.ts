import { equallySpaced, lagrange, largestError, runge } from '../../math';
import { fmt, verdict, type ExerciseLogic } from '../kit/exercise/types';

/** lagrange-wiggle: the lowest degree n (2..12) at which P_n's largest error exceeds 1.5. */
export const WIGGLE_LIMIT = 1.5;
export const DEGREES = { min: 2, max: 12 } as const;
export function wiggle(n: number): number {
  const knots = equallySpaced(n);
  const P = lagrange(
    knots,
    knots.map((x) => [runge(x)]),
  );
  return largestError(runge, (x) => P(x)[0]!).error;
}
const firstPast = (): number => {
  for (let n = DEGREES.min; n <= DEGREES.max; n++) if (wiggle(n) > WIGGLE_LIMIT) return n;
  return DEGREES.max;
};
export const lagrangeDegree: ExerciseLogic<{ degree: number }> = {
  id: 'lagrange-degree',
  check({ degree }) {
    const e = wiggle(degree);
    if (e <= WIGGLE_LIMIT)
      return verdict(false, `P${degree}'s largest error is ${fmt(e)}: not above ${WIGGLE_LIMIT} yet.`);
    for (let n = DEGREES.min; n < degree; n++) {
      const en = wiggle(n);
      if (en > WIGGLE_LIMIT)
        return verdict(
          false,
          `P${degree} errs by ${fmt(e)}, but a lower degree already does: P${n} errs by ${fmt(en)}.`,
        );
    }
    return verdict(
      true,
      `P${degree} errs by ${fmt(e)} > ${WIGGLE_LIMIT}, and every lower degree stays at or below ${WIGGLE_LIMIT} (P${degree - 1}: ${fmt(wiggle(degree - 1))}).`,
    );
  },
  solution: () => ({ degree: firstPast() }),
};
