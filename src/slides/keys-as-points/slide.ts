import { POSE_RANGE } from '../kit/avars';
import { choice, int, points } from '../kit/schema';
import { defineSlide } from '../types';

export const AXES = ['x', 'y', 't1', 't2', 't3'] as const;

export default defineSlide({
  id: 'keys-as-points',
  title: 'What is the key?',
  notes: `Hand-drawn keys are hard to interpolate. In computer animation a key is a set of parameters, the avars of the rig: here five (root x, root y and three joint angles). A sequence of keys is a sequence of points in a 5-D space, and the in-betweens are points on a curve through them.

Scrub the clock: the arm on the left and the dot in parameter space on the right move together. Pick a key and drag its sliders: its point moves in the cube, and so does the path near it. Change which three avars are the axes: the same motion seen from another 3-D slice of the 5-D space. Orbit the cube with the mouse.

Mention that Pixar characters have hundreds of avars (the face alone many dozens): the same idea, a point in a space of hundreds of dimensions. Ask: what does a straight line between two keys in parameter space look like for the arm? (Each joint turns at a steady rate; the hand does not move on a straight line.)`,
  params: {
    keys: points(
      [
        [-0.6, 0, 60, -40, -30],
        [-0.2, 0.25, 15, 55, 45],
        [0.3, -0.1, -35, 85, -60],
        [0.6, 0.15, 100, -90, 30],
      ],
      { ...POSE_RANGE, minLength: 4, maxLength: 4, label: 'key poses (root x, root y, θ1, θ2, θ3)' },
    ),
    sel: int(0, 0, 3, 'key being edited'),
    ax: choice('t1', AXES, 'x axis avar'),
    ay: choice('t2', AXES, 'y axis avar'),
    az: choice('t3', AXES, 'z axis avar'),
  },
});
