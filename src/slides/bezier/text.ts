import { messages } from '../../i18n';

/** What the deck shows of slide `bezier` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/bezier/text', {
  title: 'Bezier Curves',
  notes: `Another variant of the same game: instead of two end points and two tangents, four control points. p1 and p4 are on the curve; p2 and p3 are off it and only pull. The tangents are hidden in the polygon: P′(0) = 3(p2 − p1), P′(1) = 3(p4 − p3). The basis matrix is the Hermite matrix times a conversion matrix, so Bézier is a variant of Hermite.

Drag p2: the arrow at p1 always points at p2 and is three times the leg (drawn at a third of its length, so it ends exactly at p2). Drag p4 and the curve end follows exactly. Move the u slider with de Casteljau on: three rounds of linear interpolation land exactly on the curve. Note the lecture switches from p1..p4 to p0..p3 on the "cont." slide (P′(0) = 3(p1 − p0)); on screen we keep p1..p4.

Ask: why "more uniform control knobs" than Hermite? (All four inputs are points, dragged in the same way, in the same units; no tangent lengths to guess.) And: where is the slope at u = 0? (Along the secant p1p2: dy/dx = (y2 − y1)/(x2 − x1).)`,
});
