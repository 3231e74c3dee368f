import { messages } from '../../i18n';

/** What the deck shows of slide `splines` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/splines/text', {
  title: 'Splines: Piecewise Polynomials',
  notes: `A spline is a piecewise polynomial: many low-degree pieces through the control points. A springy wire bent through pegs takes the shape of least bending energy, and that energy is approximated by the integral of squared curvature, here the squared second derivative.

Four curves through the same five points, each with its bending energy. The one global polynomial (Lagrange) wiggles and pays for it. Catmull-Rom is a cubic spline too; move its tension s and its energy changes, but it never goes below the natural cubic spline. The blue curve is a Hermite spline with the natural spline's tangents except at p3: drag the tip of the arrow at p3 and watch its energy rise above the natural spline's. Put it back and the two agree.

The lecture's "(cont.)" slide is in the side column in short: try to make curvature zero everywhere, and if you can't, distribute the bends as uniformly as possible; cubics are the lowest-order polynomials that interpolate two points and let the tangent at each be set, so C1 continuity is possible.

Ask: why can no tangent beat the natural spline? (It is the minimiser: it makes curvature zero where it can, at the ends, and spreads the bends as evenly as possible.) Then drag a point: which curves change everywhere, which only nearby?`,
});
