import { bool, choice, int, num, points } from '../kit/schema';
import { defineSlide } from '../types';
import { attemptParams } from '../kit/exercise/params';

export const N = 6;

export default defineSlide({
  id: 'catmull-rom',
  title: 'Catmull-Rom Splines',
  steps: 1,
  notes: `With Hermite (and Bézier) the designer must keep consecutive tangents collinear by hand to get C1: tedious. Catmull-Rom builds C1 in: the tangent at pᵢ is s(pᵢ₊₁ − pᵢ₋₁), parallel to the chord between the two neighbours. Fewer control points than Hermite or Bézier, but less freedom: you cannot set a tangent yourself.

Pick a segment: the four ringed points are the only ones that shape it (pᵢ₋₁, pᵢ, pᵢ₊₁, pᵢ₊₂); drag a point outside the rings and the highlighted segment does not move. Drag the tension s: at 0 the curve becomes straight lines with stops at the points, at 1 it swings wide. Switch the ends to "extra points" and drag p0 and p7 to steer the first and last segment. "Tension" means different things in different tools: three.js CatmullRomCurve3 multiplies (p2 − p0) by its tension, so its number is our s; cardinal-spline tools use c with tangent (1 − c)/2 · (pᵢ₊₁ − pᵢ₋₁), so s = (1 − c)/2 and their c = 0 is our s = 1/2.

Ask first (on screen, with a Reveal): what does the curve do at s = 0? (The tangents s(pᵢ₊₁ − pᵢ₋₁) vanish: straight pieces, and the curve stops at every point; the equal-u ticks, drawn at the reveal, bunch at each point.) A larger s is looser: longer tangents swing the curve wider.

Ask: the tangent arrow at p3 is parallel to which line? (The chord from p2 to p4.) And: after Catmull-Rom, what do we have at every knot? (A position and a tangent: a Hermite specification.)`,
  params: {
    ...attemptParams(),
    p: points(
      [
        [-1.9, -0.5],
        [-1.2, 0.6],
        [-0.4, -0.3],
        [0.4, 0.7],
        [1.2, -0.4],
        [1.9, 0.5],
      ],
      { min: -2.2, max: 2.2, minLength: N, maxLength: N, label: 'control points p1..p6' },
    ),
    s: num(0.5, 0, 1, 0.05, 'tension s'),
    ticks: bool(false, 'equal-u ticks'),
    guess: choice('', ['', 'smooth', 'corners', 'stops'] as const, 'your prediction'),
    seg: int(3, 1, N - 1, 'segment'),
    ends: choice('extrapolate', ['extrapolate', 'extra points'] as const, 'end tangents'),
    extra: points(
      [
        [-2.1, -1.1],
        [2.1, -0.6],
      ],
      { min: -2.2, max: 2.2, minLength: 2, maxLength: 2, label: 'extra points p0, p7' },
    ),
  },
});
