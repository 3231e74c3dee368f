import { catmullRomSpline, distanceFromPolyline } from '../../math';
import { fmt, verdict, type ExerciseLogic, type Pts } from '../kit/exercise/types';

/** catmull-rom: the largest tension (on the slider's 0.05 steps) staying within 0.07 of the polygon. */
export const BAND = 0.07;
export const TENSION_STEP = 0.05;
type CrState = { p: Pts; s: number; ends: 'extrapolate' | 'extra points'; extra: Pts };
const stray = (v: CrState, s: number): number =>
  distanceFromPolyline(
    catmullRomSpline(v.p, {
      tension: s,
      ends: v.ends === 'extrapolate' ? 'extrapolate' : { before: v.extra[0]!, after: v.extra[1]! },
    }),
    v.p,
  );
export const catmullRomBand: ExerciseLogic<CrState> = {
  id: 'catmull-rom-band',
  check(v) {
    const d = stray(v, v.s);
    if (d > BAND)
      return verdict(
        false,
        `At s = ${fmt(v.s, 2)} the curve strays ${fmt(d)} from the polygon: outside the band of ${BAND}.`,
      );
    const next = Math.round((v.s + TENSION_STEP) * 100) / 100;
    if (next <= 1) {
      const dn = stray(v, next);
      if (dn <= BAND)
        return verdict(
          false,
          `At s = ${fmt(v.s, 2)} it stays inside (${fmt(d)}), but so does s = ${fmt(next, 2)} (${fmt(dn)}): a larger tension fits.`,
        );
    }
    return verdict(
      true,
      `At s = ${fmt(v.s, 2)} the curve strays ${fmt(d)} ≤ ${BAND}; ${next <= 1 ? `at s = ${fmt(next, 2)} it strays ${fmt(stray(v, next))}, outside.` : 'no larger tension exists.'}`,
    );
  },
  solution(v) {
    let best = 0;
    for (let k = 0; k <= 20; k++) if (stray(v, k * TENSION_STEP) <= BAND) best = k * TENSION_STEP;
    return { s: Math.round(best * 100) / 100 };
  },
};
