import { choice, int } from '../kit/schema';
import { defineSlide } from '../types';

export const MAX_OBJECTS = 1000;

export default defineSlide({
  id: 'pros-cons',
  title: 'Keyframe Animation: Pros and Cons',
  notes: `Keyframing gives the animator good control over the motion, and the computer takes over much of the labour of traditional in-betweening. But it is still very labour-intensive: every key of every avar of every object is set by hand.

Drag the number of objects up: the field fills with grass blades (or people) and the count of keys grows with it, objects times avars times keys per avar. Switch to the crowd: thirty avars per person. Lengthen the shot.

Ask: how long would a thousand blades of grass in the wind take to keyframe, at a few seconds per key? That is why water, smoke, grass and crowds are simulated or procedurally generated instead, which is where this course goes later.`,
  params: {
    scene: choice('grass', ['grass', 'crowd'], 'scene'),
    objects: int(40, 1, MAX_OBJECTS, 'number of objects'),
    seconds: int(10, 1, 60, 'shot length (s)'),
  },
});
