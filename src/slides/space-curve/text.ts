import { messages } from '../../i18n';

/** What the deck shows of slide `space-curve` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/space-curve/text', {
  title: '3-D Space Curve Parameterization',
  notes: `A space curve is one parameter u mapped to three coordinates: P(u) = (x, y, z), with x = P_x(u), y = P_y(u), z = P_z(u), for u from 0 to 1.

Move the u slider: the point runs along the curve on the left and the three coordinate functions on the right read out its x, y and z at the same u. Orbit the 3-D view by dragging the background; drag a control point and watch all three graphs change together.

Ask: the curve loops round in 3-D, yet each of x(u), y(u), z(u) is an ordinary function of one variable. Why is that the big advantage of the parametric form? (Each coordinate is single-valued in u, even where the curve itself doubles back.)`,
});
