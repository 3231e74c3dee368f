import { int } from './kit/schema';
import { defineSlide } from './types';
import { attemptParams } from './exercises/params';

export default defineSlide({
  id: 'lagrange-wiggle',
  title: 'Interpolating Data with a High-Degree Polynomial is Bad!',
  notes: `The black curve is the original function, flat near both ends. We sample it at equally spaced knots and interpolate two ways: one polynomial through all of them (Lagrange, left) and a natural cubic spline, many small cubics (right). Same knots, same axes.

First show only the knots and the spline, and ask the room: "predict where P8 goes wrong." Then press → to reveal P8: it wiggles in the flat region and overshoots near the ends (highlighted, with its largest error). Drag the degree slider from 2 to 12: the polynomial gets worse, not better, near the ends, while the spline's error shrinks.

Ask: more data made the polynomial worse. Why? (Every knot affects the whole polynomial: nonlocal. High degree means room to wiggle.) This is why we move to splines.`,
  params: {
    ...attemptParams(),
    degree: int(8, 2, 12, 'polynomial degree n'),
  },
  steps: 1,
});
