import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { continuityAt } from '../../../src/math';
import continuitySlide from '../../../src/slides/continuity/slide';
import { C2_TOLERANCE, continuityC2, CUBIC_A, cubicPair } from '../../../src/slides/continuity/exercise';
import { IDENTITY } from '../../math/tolerances';
import { expectExercise, expectSolutionPasses, stateOf } from '../kit/exercise/harness';

const close = (a: readonly (readonly number[])[], b: readonly (readonly number[])[]): void =>
  a.forEach((p, i) =>
    p.forEach((x, d) => expect(Math.abs(x - b[i]![d]!), `[${i}][${d}]`).toBeLessThan(IDENTITY * 10)),
  );

const spec = continuitySlide.params;
const xy = (lo: number, hi: number): fc.Arbitrary<number[]> =>
  fc.tuple(fc.double({ min: lo, max: hi, noNaN: true }), fc.double({ min: lo, max: hi, noNaN: true }));

describe('continuity-c2 (continuity)', () => {
  it('fails the C1 default, a C0 and a broken joint, saying which derivative jumps; passes the C2 controls', () => {
    // p1 … p4 = (−2, −0.6), (−1.6, 0.4), (−0.7, 0.5), (0, 0): C1 puts b1 at 2p4 − p3 = (0.7, −0.5),
    // C2 then b2 at p2 + 4(p4 − p3) = (1.2, −1.6), worked by hand from the lecture's conditions
    const c2 = [
      [0, 0],
      [0.7, -0.5],
      [1.2, -1.6],
    ];
    const c0 = [
      [0, 0],
      [0.3, 0.8],
      [1.3, 0.5],
    ];
    const none = [
      [0.25, 0.3],
      [0.9, 0.9],
      [1.4, 0.2],
    ];
    expectExercise(spec, continuityC2, { b: c2 }, [{}, { b: c0 }, { b: none }]);
    expect(continuityC2.check(stateOf(spec)).why).toMatch(/^Only C1: P″ \(curvature\) jumps/);
    expect(continuityC2.check(stateOf(spec, { b: c0 })).why).toMatch(/^Only C0: P′ \(tangent\) jumps/);
    expect(continuityC2.check(stateOf(spec, { b: none })).why).toMatch(/^Only none: P \(position\) jumps/);
    close(continuityC2.solution(stateOf(spec)).b!, c2);
  });

  it('at the passing state the second derivatives agree exactly on both sides (P″ = 6(p2 − 2p3 + p4))', () => {
    const c = continuityAt(
      cubicPair([
        [0, 0],
        [0.7, -0.5],
        [1.2, -1.6],
      ]),
      0.5,
      1e-12,
    );
    expect(c.k).toBe(2);
    const [, p2, p3, p4] = CUBIC_A;
    // the curve's u runs over two segments, so d/du is twice d/dv of a segment: P″ scales by 4
    close(
      [c.left[2]!, c.right[2]!],
      [0, 1].map(() => [0, 1].map((d) => 4 * 6 * (p2[d]! - 2 * p3[d]! + p4[d]!))),
    );
  });

  it('the tolerance is relative: b2 moved by 0.1 % of P″ fails, by a hundredth of that passes', () => {
    const at = (dy: number): boolean =>
      continuityC2.check({
        b: [
          [0, 0],
          [0.7, -0.5],
          [1.2, -1.6 + dy],
        ],
      }).correct;
    expect(at(0)).toBe(true);
    expect(at(0.002)).toBe(false);
    expect(at(1e-6)).toBe(true);
    expect(C2_TOLERANCE).toBe(1e-3);
  });

  it('solves any state', () => {
    fc.assert(
      fc.property(fc.array(xy(-2.5, 2.5), { minLength: 3, maxLength: 3 }), (b) =>
        expectSolutionPasses(spec, continuityC2, stateOf(spec, { b })),
      ),
      { numRuns: 60, seed: 20261224 },
    );
  });
});
