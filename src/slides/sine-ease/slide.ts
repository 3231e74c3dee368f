import { int, points } from '../kit/schema';
import { defineSlide } from '../types';

/** The times of the sketch's points: the student drags v at each (keyboard: ↑ ↓ on a point). */
export const SKETCH_T = [0, 0.25, 0.5, 0.75, 1] as const;
/** Where the sketch starts: constant speed v = 1 (the slide before), so any move is the student's own. */
export const SKETCH_START = 1;
/** The grades of a sketch, by its RMS error as a fraction of the peak π/2. */
export function sketchGrade(relative: number): string {
  return relative <= 0.1
    ? 'close: that is the hump'
    : relative <= 0.25
      ? 'the shape is there'
      : 'far off: look at the slope of s(t)';
}

export default defineSlide({
  id: 'sine-ease',
  title: 'Sine Interpolation',
  notes: `Take the piece of the sine between −π/2 and π/2: it rises from −1 to 1, flat at both ends. Shift it up by one and halve it, and map t in [0, 1] onto α in [−π/2, π/2]: that is s(t) = ½ sin(tπ − π/2) + ½.

Scrub the clock and watch the small sine panel: the cursor runs along α while the object runs along the path. Look at the three plots: s is the S-shape, v is a sine hump starting and ending at 0, a is a cosine: largest at the very start and end.

Predict first: with only s(t) drawn, sketch v(t) = ds/dt by dragging the five points on the empty v plot (↑ ↓ on a focused point), then reveal: the real hump is drawn over them with the RMS error of the sketch, as a fraction of the peak π/2. Five straight pieces can come no closer than about 4 %.

Ask: the velocity is continuous, but is the acceleration? (At t = 0 it jumps from 0 to π²/2 ≈ 4.9: the sine ease still has a kick in acceleration.)`,
  steps: 1,
  params: {
    sketch: points(
      SKETCH_T.map((t) => [t, SKETCH_START]),
      {
        min: 0,
        max: 1.8,
        minLength: SKETCH_T.length,
        maxLength: SKETCH_T.length,
        label: 'your sketch of v(t)',
      },
    ),
    frames: int(14, 4, 40, 'frames'),
  },
});
