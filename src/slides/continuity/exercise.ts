import {
  BEZIER,
  c1Partner,
  c2Targets,
  continuityAt,
  matrixTimesPoints,
  piecewiseCubic,
  type Curve,
} from '../../math';
import { fmt, type ExerciseLogic, type Pts } from '../kit/exercise/types';

/**
 * continuity: the two cubic segments of the slide made C2 at their joint, from the C1 they start
 * with. The check is continuityAt on the slide's own curve: P, P′ and P″ may each jump by at most
 * C2_TOLERANCE of their size (0.1 %; the handles snap onto each order's place, so it is reachable by
 * mouse and by arrow keys).
 */

/** The first cubic's Bézier controls p1 … p4 (fixed); the joint is p4 = (0, 0). */
export const CUBIC_A = [
  [-2, -0.6],
  [-1.6, 0.4],
  [-0.7, 0.5],
  [0, 0],
] as const;
/** The second cubic's last control (fixed): the student moves its first three, b0, b1, b2. */
export const CUBIC_END = [1.9, -0.3] as const;
export const C2_TOLERANCE = 1e-3;

/** Two cubic Bézier segments: the fixed first one, and one starting with the dragged b0, b1, b2. */
export function cubicPair(b: readonly (readonly number[])[]): Curve {
  const B: number[][] = [[...b[0]!], [...b[1]!], [...b[2]!], [...CUBIC_END]];
  return piecewiseCubic(
    [CUBIC_A[0], B[0]!, B[3]!],
    [matrixTimesPoints(BEZIER, CUBIC_A), matrixTimesPoints(BEZIER, B)],
    3,
  );
}

const ORDER = ['none', 'C0', 'C1'];
const WHAT = ['P (position)', 'P′ (tangent)', 'P″ (curvature)'];
export const continuityC2: ExerciseLogic<{ b: Pts }> = {
  id: 'continuity-c2',
  check({ b }) {
    const c = continuityAt(cubicPair(b), 0.5, C2_TOLERANCE);
    if (c.k === 2)
      return {
        correct: true,
        why: `C2: P, P′ and P″ all meet (largest jump ${fmt(Math.max(...c.jumps), 4)}); the κ plot has no step.`,
      };
    const o = c.k + 1;
    const size = Math.max(Math.hypot(...c.left[o]!), Math.hypot(...c.right[o]!), 1);
    return {
      correct: false,
      why: `Only ${ORDER[o]}: ${WHAT[o]} jumps by ${fmt(c.jumps[o]!)} at the joint, ${fmt((100 * c.jumps[o]!) / size, 1)} % of its size (allowed ${100 * C2_TOLERANCE} %).`,
    };
  },
  // C0 puts b0 on the joint, C1 mirrors p3 through it, C2 then fixes b2 (c2Targets, the lecture's rule)
  solution() {
    const [, p2, p3, p4] = CUBIC_A;
    return { b: [[...p4], c1Partner(p3, p4), c2Targets(p2, p3, p4).p6] };
  },
};
