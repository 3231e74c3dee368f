import fc from 'fast-check';
import { catmullRomSpline } from '../../../src/math';
import { describe, it } from 'vitest';
import problem from '../../../src/slides/arc-length-problem/slide';
import { segmentLength } from '../../../src/slides/arc-length-problem/exercise';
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

describe('segment-length (arc-length-problem)', () => {
  const spec = problem.params;
  const keys = stateOf(spec).keys;
  it('passes the u2 (on the 0.01 grid) where 20000 chords from u1 = 0.2 reach 1.5; fails the default', () => {
    let u2 = 0.2;
    while (chords(keys, 0.2, u2 + 0.01, 2000) < 1.5) u2 += 0.01;
    const pick = [u2, u2 + 0.01].reduce((a, b) =>
      Math.abs(chords(keys, 0.2, a) - 1.5) < Math.abs(chords(keys, 0.2, b) - 1.5) ? a : b,
    );
    expectExercise(spec, segmentLength, { u1: 0.2, u2: Math.round(pick * 100) / 100 }, [
      {},
      { u1: 0, u2: 1 },
    ]);
  });
  it('solves any keys with a path longer than 1.6', () => {
    fc.assert(
      fc.property(keysArb, (k) => {
        fc.pre(chords(k, 0, 1, 400) > 1.6);
        expectSolutionPasses(spec, segmentLength, stateOf(spec, { keys: k }));
      }),
      { ...RUNS, numRuns: 10 },
    );
  });
});
