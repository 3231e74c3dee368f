import { messages } from '../../i18n';

/** What the deck shows of slide `now-what` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/now-what/text', {
  title: 'Now What?',
  notes: `We have key frames, and we have a way to specify the space curve through them. That fixes where the object goes, not when. Now we need to specify velocity to traverse the curve.

All three panels show the same curve and the same keys, driven by one clock. Left: we simply let u = t. Middle: constant speed along the path. Right: ease in and ease out. The dots are equal steps of time, so their spacing is the speed. Press K to play; drag a key and all three follow.

Ask: which of the three did the curve give us for free? (The left one, u = t, and it is the worst: it rushes through the long segment and crawls through the short ones. The other two need the arc length, the rest of this lecture.)`,
});
