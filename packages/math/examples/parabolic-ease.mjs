// A parabolic ease: constant acceleration to t1, cruise, constant deceleration from t2.
import { parabolicEase } from 'keyframing-math';

const ease = parabolicEase(0.2, 0.8);
console.log(`v0 ${ease.v0.toFixed(4)}, A ${ease.A.toFixed(4)}, D ${ease.D.toFixed(4)}`);
for (const t of [0, 0.1, 0.2, 0.5, 0.8, 0.9, 1])
  console.log(`t ${t.toFixed(1)}: s ${ease.distance(t).toFixed(4)}`);
