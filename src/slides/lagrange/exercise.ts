import { lagrangeCoefficients } from '../../math';
import { fmt, verdict, type ExerciseLogic, type Pts } from '../kit/exercise/types';

/** lagrange: three points whose parabola is a straight line, |a| ≤ 0.02. */
export const LINE_TOLERANCE = 0.02;
export const lagrangeLine: ExerciseLogic<{ pts: Pts }> = {
  id: 'lagrange-line',
  check({ pts }) {
    const u = pts.map((q) => q[0]!);
    if (Math.min(Math.abs(u[1]! - u[0]!), Math.abs(u[2]! - u[1]!), Math.abs(u[2]! - u[0]!)) < 1e-6)
      return verdict(false, 'Two points share the same u: no parabola passes through them.');
    const { coefficients } = lagrangeCoefficients(
      u,
      pts.map((q) => [q[1]!]),
    );
    const [a, b, c] = coefficients[0]! as [number, number, number];
    return Math.abs(a) <= LINE_TOLERANCE
      ? verdict(
          true,
          `a = ${fmt(a)}: the u² term is gone (allowed |a| ≤ ${LINE_TOLERANCE}), x(u) is the line ${fmt(b)}u + ${fmt(c)}.`,
        )
      : verdict(false, `a = ${fmt(a)}: the parabola still bends (needs |a| ≤ ${LINE_TOLERANCE}).`);
  },
  // the middle point onto the chord of the outer two
  solution({ pts }) {
    const [a, b, c] = pts as [number[], number[], number[]];
    const w = (b[0]! - a[0]!) / (c[0]! - a[0]! || 1);
    return { pts: [a.slice(), [b[0]!, a[1]! + w * (c[1]! - a[1]!)], c.slice()] };
  },
};
