import { num } from './schema';

/**
 * The parabolic ease's two knots as params (plain data, for a slide's metadata): t1 ends the
 * acceleration, t2 ≥ t1 starts the deceleration, in hundredths of the motion's time; 0.3 and 0.7
 * as the lecture draws them. `whose` names the ease where a slide shows more than one.
 */
export function parabolicKnots(whose = ''): { t1: ReturnType<typeof num>; t2: ReturnType<typeof num> } {
  const of = whose ? `${whose}: ` : '';
  return {
    t1: num(0.3, 0, 1, 0.01, `t1 (${of}end of acceleration)`),
    t2: num(0.7, 0, 1, 0.01, `t2 (${of}start of deceleration)`, { atLeast: 't1' }),
  };
}
