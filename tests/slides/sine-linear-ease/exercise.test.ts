import { describe, expect, it } from 'vitest';
import sineLinear from '../../../src/slides/sine-linear-ease/slide';
import { peakVelocityLimit } from '../../../src/slides/sine-linear-ease/exercise';
import { expectExercise } from '../kit/exercise/harness';

describe('peak-velocity (sine-linear-ease)', () => {
  const spec = sineLinear.params;
  it('passes k1 = 0.1, k2 = 0.9 (by hand: 1/(0.8 + 0.4/π) = 1.078), fails the default 1.250 and too short eases', () => {
    expect(1 / (0.8 + 0.4 / Math.PI)).toBeLessThan(1.1);
    expectExercise(spec, peakVelocityLimit, { k1: 0.1, k2: 0.9 }, [
      {},
      { k1: 0.05, k2: 0.95 },
      { k1: 0.1, k2: 0.8 },
    ]);
  });
});
