import { messages } from '../../i18n';

/** What the deck shows of slide `title` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/title/text', {
  title: 'Keyframing by Interpolation',
  notes: `Welcome. Today: how a computer fills in the frames between an animator's keys.

The character on the right moves through five keys (the dark outlines), at frames 0, 5, 10, 15 and 20. The faint copies are the in-between frames, four in each gap and sixteen in all: the computer made them by interpolating the keys, one equal step of time apart. Where two keys are far apart the in-betweens spread out: the same number of frames covers more ground. Drag any key and the in-betweens follow at once.

Ask the room: who decided where the faint copies go? (The curve through the keys, and the speed along it: the two halves of today's lecture.)`,
});
