import fc from 'fast-check';
import { describe, it } from 'vitest';
import { catmullRomSpline } from '../../../src/math';
import lookup from '../../../src/slides/arc-length-lookup/slide';
import { lookupHalf } from '../../../src/slides/arc-length-lookup/exercise';
import { expectExercise, expectSolutionPasses, stateOf } from '../kit/exercise/harness';

const RUNS = { numRuns: 25, seed: 20261221 };
const keysArb = fc.array(
  fc.tuple(fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: -2, max: 2, noNaN: true })),
  { minLength: 5, maxLength: 5 },
);

describe('lookup-half (arc-length-lookup)', () => {
  const spec = lookup.params;
  const keys = stateOf(spec).keys;
  it('passes the u found by hand from the rows (chords between u = i/N), fails the default 0', () => {
    const n = stateOf(spec).n;
    const c = catmullRomSpline(keys);
    const s = [0];
    for (let i = 1; i <= n; i++) {
      const [a, b] = [c.at((i - 1) / n), c.at(i / n)];
      s.push(s[i - 1]! + Math.hypot(b[0]! - a[0]!, b[1]! - a[1]!));
    }
    const half = s[n]! / 2;
    const i = s.findIndex((x) => x >= half);
    const u = (i - 1 + (half - s[i - 1]!) / (s[i]! - s[i - 1]!)) / n;
    expectExercise(spec, lookupHalf, { ans: Math.round(u * 1000) / 1000 }, [
      {},
      { ans: Math.round(u * 1000) / 1000 + 0.01 },
    ]);
  });
  it('solves any keys and N', () => {
    fc.assert(
      fc.property(keysArb, fc.integer({ min: 2, max: 40 }), (k, n) =>
        expectSolutionPasses(spec, lookupHalf, stateOf(spec, { keys: k, n })),
      ),
      RUNS,
    );
  });
});
