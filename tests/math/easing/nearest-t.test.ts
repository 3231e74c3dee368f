import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  catmullRomSpline,
  invertMonotone,
  moveAlong,
  nearestT,
  sineEase,
  type PositionInto,
} from '../../../src/math';
import { IDENTITY } from '../tolerances';
import { ARC_KEYS } from '../arc-keys';

/** Uniform motion from a to b: the nearest t of a point is its projection onto the line, clamped. */
const line =
  (a: readonly number[], b: readonly number[]): PositionInto =>
  (t, out) => {
    out[0] = a[0]! + t * (b[0]! - a[0]!);
    out[1] = a[1]! + t * (b[1]! - a[1]!);
  };

describe('nearestT: the time whose position is nearest the pointer', () => {
  it('uniform motion on a line: the clamped projection, to rounding', () => {
    const at = line([-1, 0.5], [2, -1]);
    fc.assert(
      fc.property(
        fc.double({ min: -3, max: 4, noNaN: true }),
        fc.double({ min: -3, max: 3, noNaN: true }),
        (x, y) => {
          const ex = 3;
          const ey = -1.5;
          const proj = ((x + 1) * ex + (y - 0.5) * ey) / (ex * ex + ey * ey);
          const want = Math.min(1, Math.max(0, proj));
          expect(Math.abs(nearestT(at, [x, y], { near: 0.5, tie: 0 }) - want)).toBeLessThan(IDENTITY);
        },
      ),
      { seed: 17, numRuns: 200 },
    );
  });

  it('the sine ease on the speed slides’ path: a point on the path gives its own t back where the object moves', () => {
    const motion = moveAlong(catmullRomSpline(ARC_KEYS), sineEase, { method: 'precise', samples: 200 });
    const at: PositionInto = (t, out) => void motion.atInto(t, out);
    const p = new Float64Array(3);
    fc.assert(
      fc.property(fc.double({ min: 0.1, max: 0.9, noNaN: true }), (t) => {
        motion.atInto(t, p);
        const got = nearestT(at, [p[0]!, p[1]!], { near: 0.5 });
        // One visit only: the chord's nearest point, within a chord's sagitta (400 chords) of the target.
        expect(Math.abs(got - t)).toBeLessThan(1e-4);
        const q = new Float64Array(3);
        motion.atInto(got, q);
        expect(Math.hypot(q[0]! - p[0]!, q[1]! - p[1]!)).toBeLessThan(1e-4);
      }),
      { seed: 5, numRuns: 100 },
    );
  });

  it('off the path: no farther than the best of a 20 000-sample scan (plus the tie)', () => {
    const motion = moveAlong(catmullRomSpline(ARC_KEYS), sineEase, { method: 'precise', samples: 200 });
    const at: PositionInto = (t, out) => void motion.atInto(t, out);
    const p = new Float64Array(3);
    fc.assert(
      fc.property(
        fc.double({ min: -2, max: 2, noNaN: true }),
        fc.double({ min: -1, max: 1, noNaN: true }),
        (x, y) => {
          let best = Infinity;
          for (let i = 0; i <= 20000; i++) {
            motion.atInto(i / 20000, p);
            best = Math.min(best, Math.hypot(p[0]! - x, p[1]! - y));
          }
          motion.atInto(nearestT(at, [x, y], { near: 0.3, tie: 0 }), p);
          expect(Math.hypot(p[0]! - x, p[1]! - y)).toBeLessThan(best + 1e-4);
        },
      ),
      { seed: 9, numRuns: 40 },
    );
  });

  it('where the object rests (before 0 on a plot’s time line), the t of the rest nearest the current one', () => {
    const rest: PositionInto = (t, out) => line([0, 0], [1, 0])(Math.min(1, Math.max(0, t)), out);
    const opts = { range: [-0.2, 1.2] as const, samples: 140 };
    expect(nearestT(rest, [-0.5, 0.2], { ...opts, near: 0.6 })).toBe(0); // from the motion: its first moment
    expect(nearestT(rest, [-0.5, 0.2], { ...opts, near: -0.1 })).toBeCloseTo(-0.1, 12); // already resting: stays
    expect(nearestT(rest, [1.5, 0], { ...opts, near: 0.3 })).toBe(1);
  });

  it('a path that comes back to a point: the visit nearest the current t', () => {
    const circle: PositionInto = (t, out) => {
      out[0] = Math.cos(2 * Math.PI * t);
      out[1] = Math.sin(2 * Math.PI * t);
    };
    expect(nearestT(circle, [1.2, 0], { near: 0.9 })).toBe(1);
    expect(nearestT(circle, [1.2, 0], { near: 0.1 })).toBe(0);
  });

  it('exact at the samples, and bad input: a non-finite target stays at the current t; a bad range is named', () => {
    const at = line([0, 0], [4, 0]);
    expect(nearestT(at, [1, 3], { samples: 4 })).toBe(0.25);
    expect(nearestT(at, [NaN, 0], { near: 0.4 })).toBe(0.4);
    expect(() => nearestT(at, [0, 0], { range: [1, 0] })).toThrow(/nearestT: options.range/);
  });
});

describe('invertMonotone: a plot value back to its x', () => {
  it('the square root of y from g = x², to the last bits', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), (y) => {
        expect(Math.abs(invertMonotone((x) => x * x, y) - Math.sqrt(y))).toBeLessThan(IDENTITY);
      }),
      { seed: 3, numRuns: 200 },
    );
  });
  it('the sine ease: t back from s within 1e-12, the ends exact, y outside clamped', () => {
    for (const t of [0.1, 0.37, 0.5, 0.92])
      expect(Math.abs(invertMonotone((x) => sineEase.distance(x), sineEase.distance(t)) - t)).toBeLessThan(
        IDENTITY,
      );
    expect(invertMonotone((x) => sineEase.distance(x), 0)).toBe(0);
    expect(invertMonotone((x) => sineEase.distance(x), 1)).toBe(1);
    expect(invertMonotone((x) => x, -3)).toBe(0);
    expect(invertMonotone((x) => x, 7)).toBe(1);
    expect(invertMonotone((x) => x, NaN)).toBe(0);
    expect(() => invertMonotone((x) => x, 0, 2, 1)).toThrow(/invertMonotone/);
  });
});
