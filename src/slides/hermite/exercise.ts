import { hermiteSpline, missDistance } from '../../math';
import { fmt, verdict, type ExerciseLogic, type Pts } from '../kit/exercise/types';

/** hermite: tangents such that the segment passes within 0.05 of a target point. */
export const HERMITE_TARGET: readonly number[] = [0.5, -0.6];
export const HERMITE_TOLERANCE = 0.05;
const T_LIMIT = 20;
export const hermiteThrough: ExerciseLogic<{ p: Pts; t: Pts }> = {
  id: 'hermite-through',
  check({ p, t }) {
    const miss = missDistance(hermiteSpline(p, t), [HERMITE_TARGET], 2000);
    return miss <= HERMITE_TOLERANCE
      ? verdict(true, `The curve passes ${fmt(miss)} from the target (allowed ${HERMITE_TOLERANCE}).`)
      : verdict(
          false,
          `The curve's nearest point is ${fmt(miss)} from the target (allowed ${HERMITE_TOLERANCE}).`,
        );
  },
  // P(½) = (p1 + p2)/2 + (P′(0) − P′(1))/8: keep the sum of the tangents, set their difference.
  solution({ p, t }) {
    const mid = p[0]!.map((x, d) => (x + p[1]![d]!) / 2);
    const diff = HERMITE_TARGET.map((x, d) => 8 * (x - mid[d]!));
    const sum = t[0]!.map((x, d) => x + t[1]![d]!);
    const fits = sum.every((s, d) => Math.abs(s) + Math.abs(diff[d]!) <= 2 * T_LIMIT);
    // tangents beyond the slide's ±20: their sum 0 instead (|diff|/2 ≤ 4·3.6 always fits)
    const base = fits ? sum : sum.map(() => 0);
    return { t: [base.map((s, d) => (s + diff[d]!) / 2), base.map((s, d) => (s - diff[d]!) / 2)] };
  },
  marks: () => [HERMITE_TARGET],
};
