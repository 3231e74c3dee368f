import { describe, expect, it } from 'vitest';
import { arcLength, catmullRomSpline, constantSpeed, largestPositionGap, motionSpeed, moveAlong } from '../../src/math';
import { ARC_KEYS } from './arc-keys';

const KEYS = ARC_KEYS;

describe('the table error felt: speed and position of s = t', () => {
  const curve = catmullRomSpline(KEYS);
  const L = arcLength(curve);
  const precise = moveAlong(curve, constantSpeed, { method: 'precise', samples: 200 });
  const worstSpeed = (n: number): number => {
    const m = moveAlong(curve, constantSpeed, { method: 'table', samples: n });
    let w = 0;
    for (let k = 1; k < 200; k++) w = Math.max(w, Math.abs(motionSpeed(m, (k + 0.5) / 200) - L));
    return w / L;
  };
  it('the precise inversion keeps |dP/dt| at L (relative 1e-3)', () => {
    for (let k = 1; k < 50; k++) expect(Math.abs(motionSpeed(precise, (k + 0.3) / 50) - L)).toBeLessThan(1e-3 * L);
  });
  it('a linear table lookup misses the speed, less with more rows: N = 10 worse than 50 worse than 200', () => {
    const [a, b, c] = [worstSpeed(10), worstSpeed(50), worstSpeed(200)];
    expect(a).toBeGreaterThan(b);
    expect(b).toBeGreaterThan(c);
    expect(a).toBeGreaterThan(0.05); // felt: more than 5 % off somewhere with 10 rows
  });
  it('position error falls with N', () => {
    const e = [10, 50, 200].map((n) => largestPositionGap(moveAlong(curve, constantSpeed, { method: 'table', samples: n }), precise));
    expect(e[0]!).toBeGreaterThan(e[1]!);
    expect(e[1]!).toBeGreaterThan(e[2]!);
  });
});
