import { bool, choice, points } from '../kit/schema';
import { defineSlide } from '../types';
import { attemptParams } from '../kit/exercise/params';

export default defineSlide({
  id: 'bezier-composite',
  title: 'Composing Bezier Curves',
  notes: `Two Bézier segments share the point p4: segment 1 uses p1..p4, segment 2 uses p4..p7. The curve is always continuous there, but its slope is continuous only if the control points next to the joint, p3 and p5, are collinear with it.

Set the joint to "free" and drag p3 or p5: the two arrows at p4 (the end tangent of segment 1 and the start tangent of segment 2) split apart and the curve gets a kink. Switch to "keep collinear": dragging p3 swings p5 round to the other side, the kink is gone (G1), but if the distances differ the speed still jumps. "Equal spacing" mirrors p5 and gives C1.

Ask first (the question is on screen, with three answers to pick): where must p3 and p5 be for the joint to be smooth? Then reveal the answer with the next key press (or the Reveal button).`,
  steps: 1,
  params: {
    ...attemptParams(),
    p: points(
      [
        [-1.8, -0.6],
        [-1.5, 0.5],
        [-0.6, 0.7],
        [0, 0],
        [0.6, -0.7],
        [1.3, -0.6],
        [1.8, 0.5],
      ],
      { min: -2, max: 2, minLength: 7, maxLength: 7, label: 'control points p1..p7' },
    ),
    joint: choice('free', ['free', 'collinear', 'mirrored'] as const, 'joint handles'),
    ticks: bool(true, 'equal-u ticks'),
    guess: choice('', ['', 'anywhere', 'collinear', 'mirrored'] as const, 'your prediction'),
  },
});
