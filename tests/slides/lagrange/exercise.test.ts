import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import lagrangeSlide from '../../../src/slides/lagrange/slide';
import { lagrangeLine } from '../../../src/slides/lagrange/exercise';
import { expectExercise, expectSolutionPasses, stateOf } from '../kit/exercise/harness';

const RUNS = { numRuns: 60, seed: 20261221 };

describe('lagrange-line (lagrange)', () => {
  const spec = lagrangeSlide.params;
  it('passes three collinear points, fails the default parabola and coincident knots', () => {
    expectExercise(
      spec,
      lagrangeLine,
      {
        pts: [
          [0.6, 0.4],
          [2, 1.1],
          [3.4, 1.8],
        ],
      },
      [{}],
    );
    expect(
      lagrangeLine.check(
        stateOf(spec, {
          pts: [
            [1, 0],
            [1, 1],
            [2, 2],
          ],
        }),
      ).correct,
    ).toBe(false);
  });
  it('solves ordered knots at least 0.1 apart (what the slide keeps)', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -2, max: 3.7, noNaN: true }),
        fc.double({ min: 0.1, max: 1 }),
        fc.double({ min: 0.1, max: 1 }),
        fc.array(fc.double({ min: -2, max: 4, noNaN: true }), { minLength: 3, maxLength: 3 }),
        (u0, g1, g2, xs) => {
          fc.pre(u0 + g1 + g2 <= 4);
          const us = [u0, u0 + g1, u0 + g1 + g2];
          expectSolutionPasses(spec, lagrangeLine, stateOf(spec, { pts: us.map((u, i) => [u, xs[i]!]) }));
        },
      ),
      RUNS,
    );
  });
});
