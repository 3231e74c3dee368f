import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import bezierComposite from '../../../src/slides/bezier-composite/slide';
import { bezierG1 } from '../../../src/slides/bezier-composite/exercise';
import { expectExercise, expectSolutionPasses, stateOf } from '../kit/exercise/harness';

const RUNS = { numRuns: 60, seed: 20261221 };
const xy = (lo: number, hi: number): fc.Arbitrary<number[]> =>
  fc.tuple(fc.double({ min: lo, max: hi, noNaN: true }), fc.double({ min: lo, max: hi, noNaN: true }));

describe('bezier-g1 (bezier-composite)', () => {
  const spec = bezierComposite.params;
  const p = stateOf(spec).p;
  // default: p3 (−0.6, 0.7), p4 (0, 0), p5 (0.6, −0.7): mirrored legs, C1
  it('passes collinear legs of ratio 2, fails the C1 default and a corner', () => {
    const g1 = p.map((q) => q.slice());
    g1[4] = [1.2, -1.4];
    const corner = p.map((q) => q.slice());
    corner[4] = [0.6, 0.3];
    expectExercise(spec, bezierG1, { p: g1 }, [{}, { p: corner }]);
    expect(bezierG1.check(stateOf(spec)).why).toMatch(/C1/);
  });
  it('solves any state whose joint has a direction', () => {
    fc.assert(
      fc.property(fc.array(xy(-2, 2), { minLength: 7, maxLength: 7 }), (pts) => {
        // a joint in a corner of the panel has no line through it with room on both sides
        fc.pre(Math.max(Math.abs(pts[3]![0]!), Math.abs(pts[3]![1]!)) <= 1.8);
        expectSolutionPasses(spec, bezierG1, stateOf(spec, { p: pts }));
      }),
      RUNS,
    );
  });
});
