import { bool, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export default defineSlide({
  id: 'curves-summary',
  text,
  params: {
    p: points(
      [
        [-1.8, -0.5],
        [-1.2, 0.5],
        [-0.6, 0.6],
        [0, -0.2],
        [0.6, -0.5],
        [1.2, 0.3],
        [1.8, 0.6],
      ],
      { min: -2, max: 2, minLength: 7, maxLength: 7, label: 'points p1..p7' },
    ),
    linear: bool(false, 'show linear'),
    lagrange: bool(true, 'show Lagrange'),
    hermite: bool(false, 'show Hermite'),
    bezier: bool(true, 'show Bézier'),
    catmullRom: bool(true, 'show Catmull-Rom'),
    natural: bool(true, 'show natural spline'),
  },
});
