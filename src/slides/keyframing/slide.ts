import { bool, int, points } from '../kit/schema';
import { defineSlide } from '../types';

export const KEYS = 5;

export default defineSlide({
  id: 'keyframing',
  title: 'Keyframing',
  notes: `The animator specifies the important frames, the keys. The computer generates the in-betweens automatically, by interpolation.

Scrub the playhead along the timeline: at a diamond you see a key the animator set; between them, frames the computer made. Turn the onion skin on to see all in-betweens at once, and change how many there are.

Ask: with zero in-betweens, what does playback look like? (It jumps from key to key: the traditional "pose test".) Then drag a key and watch every in-between near it move.`,
  params: {
    inbetweens: int(3, 0, 12, 'in-betweens per interval'),
    onion: bool(true, 'onion skin'),
    keys: points(
      [
        [-1.5, -0.6],
        [-0.75, 0.45],
        [0, -0.35],
        [0.75, 0.55],
        [1.5, -0.5],
      ],
      { min: -2, max: 2, minLength: KEYS, maxLength: KEYS, label: 'key positions' },
    ),
  },
});
