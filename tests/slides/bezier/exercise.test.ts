import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bezierSpline } from '../../../src/math';
import bezier from '../../../src/slides/bezier/slide';
import { bezierPeak } from '../../../src/slides/bezier/exercise';
import { expectExercise, expectSolutionPasses, stateOf } from '../kit/exercise/harness';

const RUNS = { numRuns: 60, seed: 20261221 };
const xy = (lo: number, hi: number): fc.Arbitrary<number[]> =>
  fc.tuple(fc.double({ min: lo, max: hi, noNaN: true }), fc.double({ min: lo, max: hi, noNaN: true }));

describe('bezier-peak (bezier)', () => {
  const spec = bezier.params;
  it('passes u = 0.53 near the top (u ≈ 0.526), fails u = 0.3 and u = 0.8', () => {
    const c = bezierSpline(stateOf(spec).p);
    expect(c.at(0.53)[1]!).toBeGreaterThan(c.at(0.52)[1]! - 1e-3);
    expectExercise(spec, bezierPeak, { u: 0.53 }, [{ u: 0.3 }, { u: 0.8 }]);
  });
  it('solves any control points', () => {
    fc.assert(
      fc.property(fc.array(xy(-2, 2), { minLength: 4, maxLength: 4 }), (p) =>
        expectSolutionPasses(spec, bezierPeak, stateOf(spec, { p })),
      ),
      RUNS,
    );
  });
});
