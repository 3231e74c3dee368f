import { messages } from '../../i18n';

/** What the deck shows of slide `pros-cons` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/pros-cons/text', {
  title: 'Keyframe Animation: Pros and Cons',
  notes: `Keyframing gives the animator good control over the motion, and the computer takes over much of the labour of traditional in-betweening. But it is still very labour-intensive: every key of every avar of every object is set by hand.

Drag the number of objects up: the field fills with grass blades (or people) and the count of keys grows with it, objects times avars times keys per avar. Switch to the crowd: thirty avars per person. Lengthen the shot.

Ask: how long would a thousand blades of grass in the wind take to keyframe, at a few seconds per key? That is why water, smoke, grass and crowds are simulated or procedurally generated instead, which is where this course goes later.`,
});
