import { arcLength, arcLengthTable, catmullRomSpline } from '../../math';
import { SAMPLE_STOPS } from './slide';
import { fmt, verdict, type ExerciseLogic, type Pts } from '../kit/exercise/types';

/** The speed slides' path (kit/arc-keys.ts draws the same spline through the same keys). */
const path = (keys: Pts): ReturnType<typeof catmullRomSpline> => catmullRomSpline(keys);

/** arc-length-table: the fewest samples N (of the slider's stops) with a length error below 0.1 %. */
export const TABLE_ERROR = 1e-3;
export function tableError(keys: Pts, n: number): number {
  const c = path(keys);
  const L = arcLength(c);
  return L > 0 ? Math.abs(arcLengthTable(c, n).length - L) / L : 0;
}
const pct = (e: number): string => `${fmt(100 * e, 3)} %`;
export const tableSamples: ExerciseLogic<{ keys: Pts; n: number }> = {
  id: 'table-samples',
  check({ keys, n }) {
    const e = tableError(keys, n);
    if (e >= TABLE_ERROR)
      return verdict(false, `With N = ${n} the table's length is off by ${pct(e)}: not below 0.1 % yet.`);
    const fewer = [...SAMPLE_STOPS].reverse().find((m) => m < n);
    if (fewer !== undefined && tableError(keys, fewer) < TABLE_ERROR)
      return verdict(
        false,
        `N = ${n} is off by ${pct(e)}, but fewer samples do: N = ${fewer} is off by ${pct(tableError(keys, fewer))}.`,
      );
    return verdict(
      true,
      `N = ${n} is off by ${pct(e)} < 0.1 %${fewer === undefined ? '' : `; N = ${fewer} is off by ${pct(tableError(keys, fewer))}`}.`,
    );
  },
  solution: ({ keys }) => ({
    n: SAMPLE_STOPS.find((m) => tableError(keys, m) < TABLE_ERROR) ?? SAMPLE_STOPS[SAMPLE_STOPS.length - 1],
  }),
};
