import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { catmullRomSpline } from '../../../src/math';
import table from '../../../src/slides/arc-length-table/slide';
import { tableError, tableSamples } from '../../../src/slides/arc-length-table/exercise';
import { expectExercise, expectSolutionPasses, stateOf } from '../kit/exercise/harness';

const RUNS = { numRuns: 25, seed: 20261221 };
const keysArb = fc.array(
  fc.tuple(fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: -2, max: 2, noNaN: true })),
  { minLength: 5, maxLength: 5 },
);

/** An independent arc length: 20000 chords of the same spline. */
function chords(keys: number[][], a: number, b: number, n = 20000): number {
  const c = catmullRomSpline(keys);
  let s = 0;
  let prev = c.at(a);
  for (let i = 1; i <= n; i++) {
    const q = c.at(a + ((b - a) * i) / n);
    s += Math.hypot(q[0]! - prev[0]!, q[1]! - prev[1]!);
    prev = q;
  }
  return s;
}

describe('table-samples (arc-length-table)', () => {
  const spec = table.params;
  const keys = stateOf(spec).keys;
  it('the error it reads is the chord sum against an independent length', () => {
    const L = chords(keys, 0, 1, 200000);
    expect(Math.abs(tableError(keys, 32) - (L - chords(keys, 0, 1, 32)) / L)).toBeLessThan(1e-6);
  });
  it('passes N = 32 (0.099 %), fails N = 25 (0.165 %), 40 (not the fewest) and the default', () => {
    expectExercise(spec, tableSamples, { n: 32 }, [{}, { n: 25 }, { n: 40 }]);
  });
  it('solves any keys', () => {
    fc.assert(
      fc.property(keysArb, (k) => expectSolutionPasses(spec, tableSamples, stateOf(spec, { keys: k }))),
      { ...RUNS, numRuns: 10 },
    );
  });
});
