import type { Curve, NumericArray, Side } from '../../src/math';

/**
 * A circle written by hand for tests, independent of src/math's curves: centre c, radius r, one turn
 * over u in [0, 1] counter-clockwise from angle `start` (clockwise when r < 0), with exact derivatives.
 */
export function circle(c: readonly [number, number], r: number, start = 0): Curve {
  const w = 2 * Math.PI * Math.sign(r);
  const R = Math.abs(r);
  const value = (u: number, order: number): [number, number] => {
    const x = Math.min(1, Math.max(0, Number.isNaN(u) ? 0 : u));
    const a = start + w * x + (order * Math.PI) / 2; // each derivative turns by 90° and scales by w
    const k = R * Math.abs(w) ** order * Math.sign(w) ** order;
    return order === 0
      ? [c[0] + R * Math.cos(a), c[1] + R * Math.sin(a)]
      : [k * Math.cos(a), k * Math.sin(a)];
  };
  const into = <T extends NumericArray>(u: number, order: number, out: T, offset = 0): T => {
    const [x, y] = value(u, order);
    out[offset] = x;
    out[offset + 1] = y;
    return out;
  };
  return {
    dimension: 2,
    segments: 1,
    degree: 2,
    at: (u) => value(u, 0),
    atInto: (u, out, offset) => into(u, 0, out, offset),
    derivative: (u, order = 1) => value(u, order),
    derivativeSided: (u, order, _side: Side) => value(u, order),
    derivativeInto: (u, order, out) => into(u, order, out),
    segmentOf: (u) => ({ index: 0, localU: Math.min(1, Math.max(0, u)) }),
  };
}
