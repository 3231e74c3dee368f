import { messages } from '../../i18n';

/** What the deck shows of slide `catmull-rom` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/catmull-rom/text', {
  title: 'Catmull-Rom Splines',
  notes: `With Hermite (and Bézier) the designer must keep consecutive tangents collinear by hand to get C1: tedious. Catmull-Rom builds C1 in: the tangent at pᵢ is s(pᵢ₊₁ − pᵢ₋₁), parallel to the chord between the two neighbours. Fewer control points than Hermite or Bézier, but less freedom: you cannot set a tangent yourself.

Pick a segment: the four ringed points are the only ones that shape it (pᵢ₋₁, pᵢ, pᵢ₊₁, pᵢ₊₂); drag a point outside the rings and the highlighted segment does not move. Drag the tension s: at 0 the curve becomes straight lines with stops at the points, at 1 it swings wide. Switch the ends to "extra points" and drag p0 and p7 to steer the first and last segment. "Tension" means different things in different tools: three.js CatmullRomCurve3 multiplies (p2 − p0) by its tension, so its number is our s; cardinal-spline tools use c with tangent (1 − c)/2 · (pᵢ₊₁ − pᵢ₋₁), so s = (1 − c)/2 and their c = 0 is our s = 1/2.

Ask first (on screen, with a Reveal): what does the curve do at s = 0? (The tangents s(pᵢ₊₁ − pᵢ₋₁) vanish: straight pieces, and the curve stops at every point; the equal-u ticks, drawn at the reveal, bunch at each point.) A larger s is looser: longer tangents swing the curve wider.

Ask: the tangent arrow at p3 is parallel to which line? (The chord from p2 to p4.) And: after Catmull-Rom, what do we have at every knot? (A position and a tangent: a Hermite specification.)`,
});
