import { messages } from '../../i18n';

/** What the deck shows of slide `continuity` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/continuity/text', {
  title: 'Continuity',
  notes: `Continuity at a junction comes in orders: none, position (C0, 0th order), tangent (C1, 1st order), curvature (C2, 2nd order). Left: two circular arcs, as on the lecture's slide; right: two cubic segments.

Press the four buttons to see each case, then break and restore them yourself: drag the start of the second piece away (no continuity), back onto the end of the first (it snaps: C0), turn its tangent into line (C1), then match the curvature (C2). The comb, a tooth per sample as long as the curvature, shows the curvature jump that the eye feels as a "kink in smoothness"; beside each picture the curvature κ(u) itself: at a C1 joint it steps, at a C2 joint it is continuous (for the cubics it may still bend, a kink in the plot).

Ask first (on screen, with a Reveal): the arcs start as C1, same tangent. Is the joint C1 or C2? Most say C2 because it looks smooth; the κ plot steps from +1 to −1.

Ask: the C1 pair looks smooth, so why do car designers insist on C2? (The reflections: a curvature jump shows as a break in the highlight, and a camera moving on a C1 path jerks.)`,
});
