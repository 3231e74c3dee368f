import { bezierSpline, highestPoint } from '../../math';
import { fmt, verdict, type ExerciseLogic, type Pts } from '../kit/exercise/types';

/** bezier: u at the highest point of the curve, height within 0.002 of the top. */
export const PEAK_TOLERANCE = 0.002;
export const bezierPeak: ExerciseLogic<{ p: Pts; u: number }> = {
  id: 'bezier-peak',
  check({ p, u }) {
    const c = bezierSpline(p);
    const top = highestPoint(c);
    const y = c.at(u)[1]!;
    const below = top.value - y;
    return below <= PEAK_TOLERANCE
      ? verdict(
          true,
          `P(${fmt(u, 2)}) is at height ${fmt(y)}, ${fmt(below)} below the top ${fmt(top.value)} (allowed ${PEAK_TOLERANCE}).`,
        )
      : verdict(
          false,
          `P(${fmt(u, 2)}) is at height ${fmt(y)}, ${fmt(below)} below the curve's top (allowed ${PEAK_TOLERANCE}); y′(u) is ${c.derivative(u)[1]! > 0 ? 'positive: go on' : 'negative: go back'}.`,
        );
  },
  solution({ p }) {
    return { u: Math.round(highestPoint(bezierSpline(p)).u * 100) / 100 };
  },
};
