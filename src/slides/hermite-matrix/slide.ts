import { bool, choice, num as numParam, points } from '../kit/schema';
import { defineSlide } from '../types';

export default defineSlide({
  id: 'hermite-matrix',
  title: 'Parametric Curves in Matrix Form',
  notes: `Write the cubic as P(u) = Uᵀ M B: Uᵀ = [u³, u², u, 1] is the parameter, M the coefficient matrix (for Hermite, the matrix we solved for on the last slide, always the same numbers), and B the geometric information: P(0), P(1), P′(0), P′(1), one row each, one column per coordinate.

Here a composite curve of two Hermite segments. Segment i uses B = [pᵢ; pᵢ₊₁; p′ᵢ; p′ᵢ₊₁]: neighbours share a point and its tangent, so the curve is smooth at the joint. Pick a segment and move u: Uᵀ changes, M never does, and B follows when you drag a point or a tangent tip. Point at an entry of M (hover, or Tab to it): the row of B it multiplies lights up, and so does that point or tangent in the picture.

Ask: drag the tangent at the joint p2. Which B changes, the first segment's or the second's? (Both: p′2 is the last row of the first B and the third row of the second. That sharing is what keeps the joint smooth.)`,
  params: {
    p: points(
      [
        [-2, -0.6],
        [0, 0.7],
        [2, -0.5],
      ],
      { min: -3, max: 3, minLength: 3, maxLength: 3, label: 'p1, p2, p3' },
    ),
    t: points(
      [
        [1.2, 3],
        [3, 0],
        [1.5, -3],
      ],
      { min: -20, max: 20, minLength: 3, maxLength: 3, label: 'p′1, p′2, p′3' },
    ),
    // a choice of two, not a slider with two stops; old links' seg=1 / seg=2 read the same
    seg: choice('1', ['1', '2'] as const, 'segment i'),
    u: numParam(0.4, 0, 1, 0.01, 'u'),
    ticks: bool(false, 'equal-u ticks'),
  },
});
