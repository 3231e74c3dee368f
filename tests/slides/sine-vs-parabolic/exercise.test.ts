import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import sineVsParabolic from '../../../src/slides/sine-vs-parabolic/slide';
import { easeOrder, orderLabel } from '../../../src/slides/sine-vs-parabolic/exercise';
import { expectExercise, expectSolutionPasses, stateOf } from '../kit/exercise/harness';

const RUNS = { numRuns: 60, seed: 20261221 };
const unit = fc.integer({ min: 0, max: 100 }).map((k) => k / 100);

describe('ease-order (sine-vs-parabolic)', () => {
  const spec = sineVsParabolic.params;
  it('at t1 = 0.3, t2 = 0.7: parabolic 4.76 < sine π²/2 = 4.93 < sine + linear π/(2·0.25·f) = 7.68', () => {
    const f = 0.5 + 1 / Math.PI; // k1 = 0.25, k2 = 0.75: 2k1/π + (k2 − k1) + 2(1 − k2)/π
    expect(Math.PI / (2 * 0.25 * f)).toBeCloseTo(7.678, 3);
    expect(orderLabel('psl')).toBe('parabolic < sine < sine + linear');
    expectExercise(spec, easeOrder, { order: 'psl' }, [{}, { order: 'slp' }, { order: 'spl' }]);
  });
  it('with a short acceleration (t1 = 0.1) the parabolic ease is the least gentle', () => {
    expect(easeOrder.check(stateOf(spec, { t1: 0.1, t2: 0.9, order: 'slp' })).correct).toBe(true);
  });
  it('solves any t1 ≤ t2 and says why a wrong order is wrong', () => {
    fc.assert(
      fc.property(unit, unit, (a, b) => {
        const from = stateOf(spec, { t1: Math.min(a, b), t2: Math.max(a, b), order: 'lps' });
        expectSolutionPasses(spec, easeOrder, from);
      }),
      RUNS,
    );
    expect(easeOrder.check(stateOf(spec, { order: 'lps' })).why).toMatch(/sine \+ linear peaks at 7\.68/);
  });
});
