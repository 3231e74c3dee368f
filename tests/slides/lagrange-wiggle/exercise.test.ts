import { describe, expect, it } from 'vitest';
import { equallySpaced, runge } from '../../../src/math';
import lagrangeWiggle from '../../../src/slides/lagrange-wiggle/slide';
import { lagrangeDegree, wiggle } from '../../../src/slides/lagrange-wiggle/exercise';
import { expectExercise, stateOf } from '../kit/exercise/harness';

describe('lagrange-degree (lagrange-wiggle)', () => {
  const spec = lagrangeWiggle.params;
  it('the errors it reads are the Runge errors (an independent dense scan at n = 10)', () => {
    const knots = equallySpaced(10);
    // Newton's divided differences, not the barycentric form the check uses
    const c = knots.map(runge);
    for (let j = 1; j < c.length; j++)
      for (let i = c.length - 1; i >= j; i--) c[i] = (c[i]! - c[i - 1]!) / (knots[i]! - knots[i - j]!);
    const P = (x: number): number => c.reduceRight((acc, ci, i) => acc * (x - knots[i]!) + ci, 0);
    let worst = 0;
    for (let i = 0; i <= 20000; i++)
      worst = Math.max(worst, Math.abs(P(-1 + i / 10000) - runge(-1 + i / 10000)));
    expect(Math.abs(wiggle(10) - worst)).toBeLessThan(1e-3);
  });
  it('passes n = 10 (error 1.92; n = 2…9 stay below 1.05), fails 8, 12 and the default', () => {
    expectExercise(spec, lagrangeDegree, { degree: 10 }, [{ degree: 8 }, { degree: 12 }, { degree: 2 }]);
    expect(lagrangeDegree.check(stateOf(spec, { degree: 12 })).why).toMatch(/P10/);
  });
});
