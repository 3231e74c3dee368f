import { messages } from '../../i18n';

/** What the deck shows of slide `hermite-matrix` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/hermite-matrix/text', {
  title: 'Parametric Curves in Matrix Form',
  notes: `Write the cubic as P(u) = Uᵀ M B: Uᵀ = [u³, u², u, 1] is the parameter, M the coefficient matrix (for Hermite, the matrix we solved for on the last slide, always the same numbers), and B the geometric information: P(0), P(1), P′(0), P′(1), one row each, one column per coordinate.

Here a composite curve of two Hermite segments. Segment i uses B = [pᵢ; pᵢ₊₁; p′ᵢ; p′ᵢ₊₁]: neighbours share a point and its tangent, so the curve is smooth at the joint. Pick a segment and move u: Uᵀ changes, M never does, and B follows when you drag a point or a tangent tip. Point at an entry of M (hover, or Tab to it): the row of B it multiplies lights up, and so does that point or tangent in the picture.

Ask: drag the tangent at the joint p2. Which B changes, the first segment's or the second's? (Both: p′2 is the last row of the first B and the third row of the second. That sharing is what keeps the joint smooth.)`,
});
