import { messages } from '../../i18n';

/** What the deck shows of slide `composite-segments` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/composite-segments/text', {
  title: 'Local Control: Composite Segments',
  notes: `Instead of one polynomial through everything, divide the curve into segments, each a simple parametric piece, and keep continuity where they meet: position, tangent, curvature.

The colours alternate per segment; each joint says what it keeps, computed from the two segments' derivatives there. Switch the scheme: linear keeps only position (C0), Catmull-Rom keeps the tangent too (C1), the natural cubic spline also keeps curvature (C2). Drag a point and watch which segments change.

Ask: the natural spline is C2 everywhere, Catmull-Rom only C1. What does the natural spline pay for it? (Drag one point: every segment moves; its control is no longer local.)`,
});
