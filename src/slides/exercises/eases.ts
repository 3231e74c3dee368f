import { parabolicEase, peakAcceleration, peakVelocity, sineEase, sineLinearEase } from '../../math';
import { EASE_ORDERS } from './params';
import { fmt, type ExerciseLogic, type Verdict } from './types';

/** The exercises of the ease part: each check computed by src/math's closed-form peaks. */

const verdict = (correct: boolean, why: string): Verdict => ({ correct, why });

/** sine-linear-ease: peak velocity ≤ 1.1 with ease-in and ease-out each at least 0.1 long. */
export const PEAK_V = 1.1;
export const MIN_EASE = 0.1;
export const peakVelocityLimit: ExerciseLogic<{ k1: number; k2: number }> = {
  id: 'peak-velocity',
  check({ k1, k2 }) {
    const v = peakVelocity(sineLinearEase(k1, k2));
    const out = 1 - k2;
    if (k1 < MIN_EASE - 1e-9 || out < MIN_EASE - 1e-9)
      return verdict(false, `The ease-in lasts ${fmt(k1, 2)} and the ease-out ${fmt(out, 2)}: each must last at least ${MIN_EASE}.`);
    return v <= PEAK_V + 1e-9
      ? verdict(true, `Peak velocity ${fmt(v)} ≤ ${PEAK_V}: a long cruise at constant speed keeps the peak low.`)
      : verdict(false, `Peak velocity ${fmt(v)} > ${PEAK_V}: the sine phases cover too little distance, so the cruise must go faster.`);
  },
  solution: () => ({ k1: MIN_EASE, k2: 1 - MIN_EASE }),
};

/** parabolic-ease: a quick stop, deceleration D = 2A to 1 %. */
export const RATIO_TOLERANCE = 0.02;
export const decelTwice: ExerciseLogic<{ t1: number; t2: number }> = {
  id: 'decel-twice',
  check({ t1, t2 }) {
    if (t1 <= 0 || t2 >= 1) return verdict(false, 'With t1 = 0 or t2 = 1 one phase is instantaneous: A or D is infinite.');
    const e = parabolicEase(t1, t2);
    const r = e.D / e.A;
    return Math.abs(r - 2) <= RATIO_TOLERANCE
      ? verdict(true, `A = ${fmt(e.A)}, D = ${fmt(e.D)}: D/A = ${fmt(r)}, since A·t1 = D·(1 − t2) = v0 means D/A = t1/(1 − t2).`)
      : verdict(false, `A = ${fmt(e.A)}, D = ${fmt(e.D)}: D/A = ${fmt(r)}, not 2 (allowed ±${RATIO_TOLERANCE}).`);
  },
  // D/A = t1/(1 − t2) = 2: keep t1 (even hundredths, so t2 is on the slider's grid), t2 = 1 − t1/2
  solution({ t1 }) {
    const a = Math.min(0.66, Math.max(0.1, Math.round(t1 * 50) / 50)); // t1 ≤ t2 = 1 − t1/2 needs t1 ≤ 2/3
    return { t1: a, t2: Math.round((1 - a / 2) * 100) / 100 };
  },
};

/** sine-vs-parabolic: the order of sine, sine + linear (k1 = 0.25, k2 = 0.75) and the slide's parabolic by peak |a|. */
export const ORDER_K: readonly [number, number] = [0.25, 0.75];
type Order = (typeof EASE_ORDERS)[number];
const NAMES = { s: 'sine', l: 'sine + linear', p: 'parabolic' } as const;
const peaks = (t1: number, t2: number): Record<'s' | 'l' | 'p', number> => ({
  s: peakAcceleration(sineEase),
  l: peakAcceleration(sineLinearEase(ORDER_K[0], ORDER_K[1])),
  p: peakAcceleration(parabolicEase(t1, t2)),
});
const sorted = (a: Record<'s' | 'l' | 'p', number>): Order =>
  (['s', 'l', 'p'] as const).slice().sort((x, y) => a[x] - a[y]).join('') as Order;
export function orderLabel(o: string): string {
  return [...o].map((c) => NAMES[c as keyof typeof NAMES]).join(' < ');
}
export const easeOrder: ExerciseLogic<{ t1: number; t2: number; order: Order }> = {
  id: 'ease-order',
  check({ t1, t2, order }) {
    const a = peaks(t1, t2);
    const list = (['s', 'l', 'p'] as const).map((k) => `${NAMES[k]} ${fmt(a[k], 2)}`).join(', ');
    if (order === '') return verdict(false, 'Choose an order first.');
    // right when each neighbour pair is in order (ties within 1e-9 either way); else name the first pair out of order
    const o = [...order] as ('s' | 'l' | 'p')[];
    const bad = o.findIndex((c, i) => i > 0 && a[o[i - 1]!] > a[c] + 1e-9);
    if (bad < 0) return verdict(true, `Peak |a|: ${list}. Gentlest first: ${orderLabel(order)}.`);
    const [x, y] = [o[bad - 1]!, o[bad]!];
    return verdict(false, `${NAMES[x]} peaks at ${fmt(a[x], 2)}, above ${NAMES[y]} at ${fmt(a[y], 2)}: it cannot come before it.`);
  },
  solution: ({ t1, t2 }) => ({ order: sorted(peaks(t1, t2)) }),
};

/** The options of the order question, in words. */
export const ORDER_LABELS: Record<string, string> = Object.fromEntries(EASE_ORDERS.map((o) => [o, orderLabel(o)]));
