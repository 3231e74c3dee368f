import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { catmullRomSpline } from '../../../src/math';
import catmullRom from '../../../src/slides/catmull-rom/slide';
import { catmullRomBand } from '../../../src/slides/catmull-rom/exercise';
import { expectExercise, expectSolutionPasses, stateOf } from '../kit/exercise/harness';

const RUNS = { numRuns: 60, seed: 20261221 };
const xy = (lo: number, hi: number): fc.Arbitrary<number[]> =>
  fc.tuple(fc.double({ min: lo, max: hi, noNaN: true }), fc.double({ min: lo, max: hi, noNaN: true }));

describe('catmull-rom-band (catmull-rom)', () => {
  const spec = catmullRom.params;
  it('the largest tension within 0.07 of the default polygon is 0.35 (independent: a chord-distance scan)', () => {
    const p = stateOf(spec).p;
    const stray = (s: number): number => {
      const c = catmullRomSpline(p, { tension: s });
      let worst = 0;
      for (let i = 0; i <= 5000; i++) {
        const q = c.at(i / 5000);
        let near = Infinity;
        for (let k = 0; k < p.length - 1; k++) {
          const [a, b] = [p[k]!, p[k + 1]!];
          const t = Math.max(
            0,
            Math.min(
              1,
              ((q[0]! - a[0]!) * (b[0]! - a[0]!) + (q[1]! - a[1]!) * (b[1]! - a[1]!)) /
                ((b[0]! - a[0]!) ** 2 + (b[1]! - a[1]!) ** 2),
            ),
          );
          near = Math.min(
            near,
            Math.hypot(q[0]! - a[0]! - t * (b[0]! - a[0]!), q[1]! - a[1]! - t * (b[1]! - a[1]!)),
          );
        }
        worst = Math.max(worst, near);
      }
      return worst;
    };
    expect(stray(0.35)).toBeLessThan(0.07);
    expect(stray(0.4)).toBeGreaterThan(0.07);
    expectExercise(spec, catmullRomBand, { s: 0.35 }, [{}, { s: 0.3 }, { s: 1 }]);
  });
  it('solves any points (s = 0 always stays on the polygon)', () => {
    fc.assert(
      fc.property(fc.array(xy(-2.2, 2.2), { minLength: 6, maxLength: 6 }), (p) =>
        expectSolutionPasses(spec, catmullRomBand, stateOf(spec, { p })),
      ),
      { ...RUNS, numRuns: 15 },
    );
  });
});
