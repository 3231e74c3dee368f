import { bezierSpline, continuityAt } from '../../math';
import { fmt, verdict, type ExerciseLogic, type Pts } from '../kit/exercise/types';

/**
 * bezier-composite: the joint p4 G1 but not C1, the lecture's distinction: the tangents on both sides
 * point the same way (within 1°) but their lengths differ (speed ratio outside [0.8, 1.25]).
 */
export const G1_DEGREES = 1;
export const SPEED_RATIO = 1.25;
export const bezierG1: ExerciseLogic<{ p: Pts }> = {
  id: 'bezier-g1',
  check({ p }) {
    const c = continuityAt(bezierSpline(p), 0.5, 1 - Math.cos((G1_DEGREES * Math.PI) / 180));
    const [l, r] = [c.left[1]!, c.right[1]!];
    const [nl, nr] = [Math.hypot(...l), Math.hypot(...r)];
    if (nl === 0 || nr === 0)
      return verdict(false, 'A leg has zero length (p3 or p5 on p4): the tangent has no direction there.');
    const deg =
      (Math.acos(Math.max(-1, Math.min(1, (l[0]! * r[0]! + l[1]! * r[1]!) / (nl * nr)))) * 180) / Math.PI;
    const ratio = nr / nl;
    if (!c.g1)
      return verdict(
        false,
        `The tangents differ by ${fmt(deg, 1)}° (allowed ${G1_DEGREES}°): the joint has a corner, not even G1.`,
      );
    if (ratio <= SPEED_RATIO && ratio >= 1 / SPEED_RATIO)
      return verdict(
        false,
        `Same direction (${fmt(deg, 1)}°), but the speed ratio ${fmt(ratio, 2)} is within [${fmt(1 / SPEED_RATIO, 2)}, ${SPEED_RATIO}]: that is (nearly) C1. Make one leg clearly longer.`,
      );
    return verdict(
      true,
      `Same direction (${fmt(deg, 1)}° apart) with speed ratio ${fmt(ratio, 2)}: G1 (geometrically smooth) but P′ jumps, so not C1.`,
    );
  },
  // p5 on the ray from p3 through p4, its leg twice (or half) as long; where that leaves the panel,
  // p3 moved to half of p5's leg; where that leaves too, both placed on a short line towards the centre
  solution({ p }) {
    const [p3, p4, p5] = [p[2]!, p[3]!, p[4]!];
    const leg = p4.map((x, d) => x - p3[d]!);
    const inside = (q: readonly number[]): boolean => q.every((x) => Math.abs(x) <= 2);
    const q = p.map((x) => x.slice());
    for (const k of [2, 0.5, 0.25]) {
      const at = p4.map((x, d) => x + k * leg[d]!);
      if (Math.hypot(...leg) > 1e-6 && inside(at)) {
        q[4] = at;
        return { p: q };
      }
    }
    const back = p4.map((x, d) => x - 0.5 * (p5[d]! - x));
    if (Math.hypot(...p5.map((x, d) => x - p4[d]!)) > 1e-6 && inside(back)) {
      q[2] = back;
      return { p: q };
    }
    const n = Math.hypot(...p4) || 1;
    const e = Math.hypot(...p4) > 1e-9 ? p4.map((x) => -x / n) : [1, 0];
    q[2] = p4.map((x, d) => x - 0.2 * e[d]!);
    q[4] = p4.map((x, d) => x + 0.4 * e[d]!);
    return { p: q };
  },
};
