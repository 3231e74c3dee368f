import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { rayAtZ } from '../../../src/math';
import { IDENTITY } from '../tolerances';

describe('rayAtZ', () => {
  it('meets the plane exactly where the line crosses it', () => {
    expect(rayAtZ([0, 0, 10], [1, 2, 8], 0)).toEqual([5, 10, 0]);
    expect(rayAtZ([3.4, 2.9, 5.6], [3.4, 2.9, 4.6], 0.5)).toEqual([3.4, 2.9, 0.5]);
    // `through` on the plane already: itself
    const q = rayAtZ([1, 1, 5], [0.2, -0.3, 0.7], 0.7)!;
    [0.2, -0.3, 0.7].forEach((v, i) => expect(Math.abs(q[i]! - v)).toBeLessThan(IDENTITY));
  });

  it('is null edge-on, behind the origin, or for non-finite input', () => {
    expect(rayAtZ([0, 0, 1], [1, 0, 1], 0)).toBeNull();
    expect(rayAtZ([0, 0, 10], [0, 0, 9], 11)).toBeNull();
    expect(rayAtZ([0, 0, NaN], [0, 0, 9], 0)).toBeNull();
  });

  it('lies on the line and on the plane (seeded)', () => {
    const c = fc.double({ min: -10, max: 10, noNaN: true });
    fc.assert(
      fc.property(
        fc.tuple(c, c, c),
        fc.tuple(c, c, c),
        fc.double({ min: -2, max: 2, noNaN: true }),
        (o, p, z) => {
          const q = rayAtZ(o, p, z);
          if (!q) return;
          expect(q[2]).toBe(z);
          // collinear with o and p: the cross product of (p − o) and (q − o) vanishes, relative to their sizes
          const a = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
          const b = [q[0] - o[0], q[1] - o[1], q[2] - o[2]];
          const cross = [
            a[1]! * b[2]! - a[2]! * b[1]!,
            a[2]! * b[0]! - a[0]! * b[2]!,
            a[0]! * b[1]! - a[1]! * b[0]!,
          ];
          const scale = Math.max(1, Math.hypot(...a) * Math.hypot(...b));
          expect(Math.hypot(...cross) / scale).toBeLessThan(1e3 * IDENTITY);
        },
      ),
      { seed: 16, numRuns: 300 },
    );
  });
});
