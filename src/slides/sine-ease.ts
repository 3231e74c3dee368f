import { choice, int } from './kit/schema';
import { defineSlide } from './types';

export default defineSlide({
  id: 'sine-ease',
  title: 'Sine Interpolation',
  notes: `Take the piece of the sine between −π/2 and π/2: it rises from −1 to 1, flat at both ends. Shift it up by one and halve it, and map t in [0, 1] onto α in [−π/2, π/2]: that is s(t) = ½ sin(tπ − π/2) + ½.

Scrub the clock and watch the small sine panel: the cursor runs along α while the object runs along the path. Look at the three plots: s is the S-shape, v is a sine hump starting and ending at 0, a is a cosine: largest at the very start and end.

Ask: the velocity is continuous, but is the acceleration? (At t = 0 it jumps from 0 to π²/2 ≈ 4.9: the sine ease still has a kick in acceleration.)`,
  steps: 1,
  params: {
    guess: choice('', ['', 'ends', 'middle', 'never'] as const, 'your prediction'),
    frames: int(14, 4, 40, 'frames'),
  },
});
