import { arcLengthTable, catmullRomSpline, uAtArcLength } from '../../math';
import { fmt, verdict, type ExerciseLogic, type Pts } from '../kit/exercise/types';

/** The speed slides' path (kit/arc-keys.ts draws the same spline through the same keys). */
const path = (keys: Pts): ReturnType<typeof catmullRomSpline> => catmullRomSpline(keys);

/** arc-length-lookup: u for s = L/2 read from the table shown (linear between rows), to 0.005. */
export const LOOKUP_TOLERANCE = 0.005;
const halfway = (keys: Pts, n: number): { u: number; half: number } => {
  const table = arcLengthTable(path(keys), n);
  return { u: uAtArcLength(table, table.length / 2, 'linear'), half: table.length / 2 };
};
export const lookupHalf: ExerciseLogic<{ keys: Pts; n: number; ans: number }> = {
  id: 'lookup-half',
  check({ keys, n, ans }) {
    const { u, half } = halfway(keys, n);
    const off = Math.abs(ans - u);
    return off <= LOOKUP_TOLERANCE
      ? verdict(
          true,
          `u = ${fmt(ans)}: the table gives s = ${fmt(half)} (half its length) at u = ${fmt(u, 4)}, ${fmt(off, 4)} away (allowed ${LOOKUP_TOLERANCE}).`,
        )
      : verdict(
          false,
          `u = ${fmt(ans)} is ${fmt(off)} from where the table reaches s = ${fmt(half)} (allowed ${LOOKUP_TOLERANCE}): it lies ${ans < u ? 'further on' : 'earlier'}.`,
        );
  },
  solution: ({ keys, n }) => ({ ans: Math.round(halfway(keys, n).u * 1000) / 1000 }),
};
