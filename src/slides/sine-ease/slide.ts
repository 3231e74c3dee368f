import { int, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

/** The times of the sketch's points: the student drags v at each (keyboard: ↑ ↓ on a point). */
export const SKETCH_T = [0, 0.25, 0.5, 0.75, 1] as const;
/** Where the sketch starts: constant speed v = 1 (the slide before), so any move is the student's own. */
export const SKETCH_START = 1;
/** The grade of a sketch, by its RMS error as a fraction of the peak π/2 (its words: demo-text's `grades`). */
export function sketchGrade(relative: number): 'close' | 'shape' | 'far' {
  return relative <= 0.1 ? 'close' : relative <= 0.25 ? 'shape' : 'far';
}

export default defineSlide({
  id: 'sine-ease',
  text,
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
