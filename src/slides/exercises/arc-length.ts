import { arcLength, arcLengthAt, arcLengthTable, catmullRomSpline, preciseArcLengthTable, uAtArcLength } from '../../math';
import { SAMPLE_STOPS } from '../arc-length-table';
import { fmt, type ExerciseLogic, type Verdict } from './types';

/** The exercises of the arc-length part: each check computed by src/math from the slide's keys. */

type Pts = number[][];
const verdict = (correct: boolean, why: string): Verdict => ({ correct, why });
/** The speed slides' path (kit/arc-keys.ts draws the same spline through the same keys). */
const path = (keys: Pts): ReturnType<typeof catmullRomSpline> => catmullRomSpline(keys);

/** arc-length-problem: u1, u2 with arclength(u1, u2) = 1.5 to 0.05 (a u step of 0.01 moves s by up to 0.08). */
export const SEGMENT_LENGTH = 1.5;
export const SEGMENT_TOLERANCE = 0.05;
export const segmentLength: ExerciseLogic<{ keys: Pts; u1: number; u2: number }> = {
  id: 'segment-length',
  check({ keys, u1, u2 }) {
    const s = arcLength(path(keys), Math.min(u1, u2), Math.max(u1, u2));
    const off = Math.abs(s - SEGMENT_LENGTH);
    return off <= SEGMENT_TOLERANCE
      ? verdict(true, `arclength(${fmt(u1, 2)}, ${fmt(u2, 2)}) = ${fmt(s)}, ${fmt(off)} from ${SEGMENT_LENGTH} (allowed ${SEGMENT_TOLERANCE}).`)
      : verdict(false, `arclength(${fmt(u1, 2)}, ${fmt(u2, 2)}) = ${fmt(s)}: ${s < SEGMENT_LENGTH ? 'too short' : 'too long'} by ${fmt(off)} (allowed ${SEGMENT_TOLERANCE}).`);
  },
  // keep u1 if an u2 on the slider's 0.01 grid fits, else the u1 (from 0) that fits best
  solution({ keys, u1 }) {
    const table = preciseArcLengthTable(path(keys), 400);
    const best = (a: number): { u2: number; off: number } => {
      const sa = arcLengthAt(table, a);
      let r = { u2: a, off: Infinity };
      for (let k = 0; k <= 100; k++) {
        const off = Math.abs(Math.abs(arcLengthAt(table, k / 100) - sa) - SEGMENT_LENGTH);
        if (off < r.off) r = { u2: k / 100, off };
      }
      return r;
    };
    let r = { u1, ...best(u1) };
    for (let k = 0; k <= 100 && r.off > SEGMENT_TOLERANCE / 2; k++) {
      const c = { u1: k / 100, ...best(k / 100) };
      if (c.off < r.off) r = c;
    }
    return { u1: r.u1, u2: r.u2 };
  },
};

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
    if (e >= TABLE_ERROR) return verdict(false, `With N = ${n} the table's length is off by ${pct(e)}: not below 0.1 % yet.`);
    const fewer = [...SAMPLE_STOPS].reverse().find((m) => m < n);
    if (fewer !== undefined && tableError(keys, fewer) < TABLE_ERROR)
      return verdict(false, `N = ${n} is off by ${pct(e)}, but fewer samples do: N = ${fewer} is off by ${pct(tableError(keys, fewer))}.`);
    return verdict(true, `N = ${n} is off by ${pct(e)} < 0.1 %${fewer === undefined ? '' : `; N = ${fewer} is off by ${pct(tableError(keys, fewer))}`}.`);
  },
  solution: ({ keys }) => ({ n: SAMPLE_STOPS.find((m) => tableError(keys, m) < TABLE_ERROR) ?? SAMPLE_STOPS[SAMPLE_STOPS.length - 1] }),
};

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
      ? verdict(true, `u = ${fmt(ans)}: the table gives s = ${fmt(half)} (half its length) at u = ${fmt(u, 4)}, ${fmt(off, 4)} away (allowed ${LOOKUP_TOLERANCE}).`)
      : verdict(false, `u = ${fmt(ans)} is ${fmt(off)} from where the table reaches s = ${fmt(half)} (allowed ${LOOKUP_TOLERANCE}): it lies ${ans < u ? 'further on' : 'earlier'}.`);
  },
  solution: ({ keys, n }) => ({ ans: Math.round(halfway(keys, n).u * 1000) / 1000 }),
};
