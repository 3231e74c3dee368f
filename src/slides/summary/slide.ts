import { choice, int, points } from '../kit/schema';
import { defineSlide } from '../types';

export const KEYS = 5;
export const MAX_FRAMES = 40;

export default defineSlide({
  id: 'summary',
  title: 'Summary: from Keys to In-betweens',
  notes: `The whole pipeline on one slide. The animator sets keys; a space curve (here Catmull-Rom) goes through them; an arc-length table turns distance into the curve parameter; a speed curve says how far along we are at each time; sampling it at equal times gives the in-betweens.

Drag a key: every later stage updates. Switch the speed curve between sine, parabolic and constant and watch the in-betweens (the dots) bunch or spread. Each stage is a link back to its slide.

Ask: which stage would you change to make the character pause halfway? (Only the speed curve: the path stays the same.) Readings: Parent, chapter 3 and appendix B; Igarashi, Moscovich and Hughes on spatial keyframing.`,
  params: {
    keys: points(
      [
        [-1.6, -0.45],
        [-0.8, 0.5],
        [0, -0.3],
        [0.8, 0.55],
        [1.6, -0.35],
      ],
      { min: -2, max: 2, minLength: KEYS, maxLength: KEYS, label: 'keys' },
    ),
    ease: choice('sine', ['sine', 'parabolic', 'constant'] as const, 'speed curve'),
    frames: int(16, 4, MAX_FRAMES, 'in-betweens'),
  },
});
