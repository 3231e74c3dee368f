import { choice, int, points } from '../kit/schema';
import { defineSlide } from '../types';

export const MAX_DOTS = 40;

export default defineSlide({
  id: 'path-through-points',
  title: 'Problem and Solution',
  notes: `The problem: generate a path through given points, passed at designated times, with smooth motion. The solution comes in three steps, and the rest of the lecture is about each of them.

Step through the three stages. One: a space curve through the points (here Catmull-Rom). The dots are frames at equal steps of the curve parameter u: see how unevenly they fall where the points are far apart. Two: distribute the frames evenly along the curve, by arc length. Three: speed control, varying the points in time; here an ease-in/ease-out that crowds frames at the start and end.

Drag a point far away in stage one and ask: why do the dots spread out there? (u is not distance: a segment gets the same share of u however long it is.)`,
  params: {
    keys: points(
      [
        [-1.6, -0.6],
        [-0.9, 0.5],
        [-0.5, 0.3],
        [0.9, 0.55],
        [1.6, -0.5],
      ],
      { min: -2, max: 2, minLength: 5, maxLength: 5, label: 'points' },
    ),
    stage: choice('curve', ['curve', 'even', 'speed'], 'solution step'),
    frames: int(16, 4, MAX_DOTS - 1, 'frames'),
  },
});
