import { messages } from '../../i18n';

/** What the deck shows of slide `speed-pipeline` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/speed-pipeline/text', {
  title: 'Speed Control',
  notes: `Now we put the two pieces together: the arc length table and the speed curve. Read the chain from right to left, as on the lecture slide: a time t*, the speed curve gives the arc length s* we should have travelled by then, the table turns s* into the parameter u*, and the curve gives the point P(u*).

Scrub t or press K. One cursor runs through all stages: the speed curve on the left, the table (u against s) in the middle, the point on the path on the right. Switch the speed curve to ease-in/ease-out: only the first stage changes, the table stays. Drag a key: only the table and the path change.

Ask: which stage does the animator design, and which does the computer derive? (The animator draws the speed curve; the table comes from the space curve alone.)`,
});
