import { parabolicEase, peakAcceleration, sineEase, sineLinearEase } from '../../math';
import { EASE_ORDERS } from '../kit/exercise/params';
import { fmt, verdict, type ExerciseLogic } from '../kit/exercise/types';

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
  (['s', 'l', 'p'] as const)
    .slice()
    .sort((x, y) => a[x] - a[y])
    .join('') as Order;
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
    return verdict(
      false,
      `${NAMES[x]} peaks at ${fmt(a[x], 2)}, above ${NAMES[y]} at ${fmt(a[y], 2)}: it cannot come before it.`,
    );
  },
  solution: ({ t1, t2 }) => ({ order: sorted(peaks(t1, t2)) }),
};

/** The options of the order question, in words. */
export const ORDER_LABELS: Record<string, string> = Object.fromEntries(
  EASE_ORDERS.map((o) => [o, orderLabel(o)]),
);
