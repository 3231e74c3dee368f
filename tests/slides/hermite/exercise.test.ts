import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import hermite from '../../../src/slides/hermite/slide';
import { hermiteThrough, HERMITE_TARGET } from '../../../src/slides/hermite/exercise';
import { expectExercise, expectSolutionPasses, stateOf } from '../kit/exercise/harness';

const RUNS = { numRuns: 60, seed: 20261221 };
const xy = (lo: number, hi: number): fc.Arbitrary<number[]> =>
  fc.tuple(fc.double({ min: lo, max: hi, noNaN: true }), fc.double({ min: lo, max: hi, noNaN: true }));

describe('hermite-through (hermite)', () => {
  const spec = hermite.params;
  it('passes tangents whose difference puts P(½) on the target, fails the default', () => {
    // P(½) = (p1 + p2)/2 + (t1 − t2)/8 with p1 (−1.6, −0.7), p2 (1.6, 0.6): t1 − t2 = 8·((0.5, −0.6) − (0, −0.05))
    expectExercise(
      spec,
      hermiteThrough,
      {
        t: [
          [2, -2.2],
          [-2, 2.2],
        ],
      },
      [{}],
    );
    expect(hermiteThrough.marks!(stateOf(spec))).toEqual([HERMITE_TARGET]);
  });
  it('solves any pair of end points and tangents', () => {
    fc.assert(
      fc.property(xy(-3, 3), xy(-3, 3), xy(-20, 20), xy(-20, 20), (a, b, s, t) =>
        expectSolutionPasses(spec, hermiteThrough, stateOf(spec, { p: [a, b], t: [s, t] })),
      ),
      RUNS,
    );
  });
});
