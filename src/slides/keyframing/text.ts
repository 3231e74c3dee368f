import { messages } from '../../i18n';

/** What the deck shows of slide `keyframing` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/keyframing/text', {
  title: 'Keyframing',
  notes: `The animator specifies the important frames, the keys. The computer generates the in-betweens automatically, by interpolation.

Scrub the playhead along the timeline: at a diamond you see a key the animator set; between them, frames the computer made. Turn the onion skin on to see all in-betweens at once, and change how many there are.

Ask: with zero in-betweens, what does playback look like? (It jumps from key to key: the traditional "pose test".) Then drag a key and watch every in-between near it move.`,
});
