import { messages } from '../../i18n';

/** What the deck shows of slide `hermite-blending` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/hermite-blending/text', {
  title: 'Blending Functions of Hermite Splines',
  notes: `Each cubic Hermite spline is a linear combination of four blending functions: read Uᵀ M as one row, and the point P(u) is that row times the geometry p1, p2, p′1, p′2.

Move the u slider. On the plot, the cursor reads the four weights; on the curve, the four weighted vectors are laid tip to tail from the origin O, each in its function's colour, and they land exactly on P(u). At u = 0 only p1's weight is 1; at u = 1 only p2's. The tangent weights are zero at both ends: tangents shape the middle, never move the ends.

Ask: the first two weights always add up to 1. Why must they? (A curve must not depend on where the origin is: move every point by the same offset and the curve must move with it; tangents are differences, so their weights may add up to anything.)`,
});
