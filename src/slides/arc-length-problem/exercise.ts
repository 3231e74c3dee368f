import { arcLength, arcLengthAt, catmullRomSpline, preciseArcLengthTable } from '../../math';
import { fmt, verdict, type ExerciseLogic, type Pts } from '../kit/exercise/types';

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
      ? verdict(
          true,
          `arclength(${fmt(u1, 2)}, ${fmt(u2, 2)}) = ${fmt(s)}, ${fmt(off)} from ${SEGMENT_LENGTH} (allowed ${SEGMENT_TOLERANCE}).`,
        )
      : verdict(
          false,
          `arclength(${fmt(u1, 2)}, ${fmt(u2, 2)}) = ${fmt(s)}: ${s < SEGMENT_LENGTH ? 'too short' : 'too long'} by ${fmt(off)} (allowed ${SEGMENT_TOLERANCE}).`,
        );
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
