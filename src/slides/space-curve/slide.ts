import { num, points } from '../kit/schema';
import { defineSlide } from '../types';

/** Half the size of the box the curve lives in (world units). */
export const R = 1;

export default defineSlide({
  id: 'space-curve',
  title: '3-D Space Curve Parameterization',
  notes: `A space curve is one parameter u mapped to three coordinates: P(u) = (x, y, z), with x = P_x(u), y = P_y(u), z = P_z(u), for u from 0 to 1.

Move the u slider: the point runs along the curve on the left and the three coordinate functions on the right read out its x, y and z at the same u. Orbit the 3-D view by dragging the background; drag a control point and watch all three graphs change together.

Ask: the curve loops round in 3-D, yet each of x(u), y(u), z(u) is an ordinary function of one variable. Why is that the big advantage of the parametric form? (Each coordinate is single-valued in u, even where the curve itself doubles back.)`,
  params: {
    u: num(0.35, 0, 1, 0.005, 'u'),
    keys: points(
      [
        [-0.9, -0.6, -0.5],
        [-0.4, 0.5, 0.6],
        [0.2, -0.2, 0.7],
        [0.6, 0.7, -0.1],
        [0.1, -0.2, -0.8],
        [0.85, -0.5, -0.3],
      ],
      { min: -R, max: R, minLength: 6, maxLength: 6, label: 'control points (x, y, z)' },
    ),
  },
});
