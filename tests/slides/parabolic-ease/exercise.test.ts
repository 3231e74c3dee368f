import fc from 'fast-check';
import { describe, it } from 'vitest';
import parabolic from '../../../src/slides/parabolic-ease/slide';
import { decelTwice } from '../../../src/slides/parabolic-ease/exercise';
import { expectExercise, expectSolutionPasses, stateOf } from '../kit/exercise/harness';

const RUNS = { numRuns: 60, seed: 20261221 };
const unit = fc.integer({ min: 0, max: 100 }).map((k) => k / 100);

describe('decel-twice (parabolic-ease)', () => {
  const spec = parabolic.params;
  it('passes t1 = 0.3, t2 = 0.85 (D/A = 0.3/0.15), fails the default (D = A) and t2 = 1', () => {
    expectExercise(spec, decelTwice, { t1: 0.3, t2: 0.85 }, [{}, { t1: 0.3, t2: 1 }, { t1: 0, t2: 0.5 }]);
  });
  it('solves any t1 ≤ t2', () => {
    fc.assert(
      fc.property(unit, unit, (a, b) =>
        expectSolutionPasses(spec, decelTwice, stateOf(spec, { t1: Math.min(a, b), t2: Math.max(a, b) })),
      ),
      RUNS,
    );
  });
});
