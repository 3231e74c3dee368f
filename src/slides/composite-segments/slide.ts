import { bool, choice, points } from '../kit/schema';
import { defineSlide } from '../types';

export const N = 6;
export const SCHEMES = ['linear', 'catmullRom', 'natural'] as const;

export default defineSlide({
  id: 'composite-segments',
  title: 'Local Control: Composite Segments',
  notes: `Instead of one polynomial through everything, divide the curve into segments, each a simple parametric piece, and keep continuity where they meet: position, tangent, curvature.

The colours alternate per segment; each joint says what it keeps, computed from the two segments' derivatives there. Switch the scheme: linear keeps only position (C0), Catmull-Rom keeps the tangent too (C1), the natural cubic spline also keeps curvature (C2). Drag a point and watch which segments change.

Ask: the natural spline is C2 everywhere, Catmull-Rom only C1. What does the natural spline pay for it? (Drag one point: every segment moves; its control is no longer local.)`,
  params: {
    scheme: choice('catmullRom', SCHEMES, 'scheme'),
    ticks: bool(false, 'equal-u ticks'),
    pts: points(
      [
        [-2, -0.5],
        [-1.2, 0.6],
        [-0.3, -0.1],
        [0.5, 0.7],
        [1.3, -0.45],
        [2, 0.35],
      ],
      { min: -2.2, max: 2.2, minLength: N, maxLength: N, label: 'points' },
    ),
  },
});
