import { messages } from '../../i18n';

/** What the deck shows of slide `keys-as-points` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/keys-as-points/text', {
  title: 'What is the key?',
  notes: `Hand-drawn keys are hard to interpolate. In computer animation a key is a set of parameters, the avars of the rig: here five (root x, root y and three joint angles). A sequence of keys is a sequence of points in a 5-D space, and the in-betweens are points on a curve through them.

Scrub the clock: the arm on the left and the dot in parameter space on the right move together. Pick a key and drag its sliders: its point moves in the cube, and so does the path near it. Change which three avars are the axes: the same motion seen from another 3-D slice of the 5-D space. Orbit the cube with the mouse.

Mention that Pixar characters have hundreds of avars (the face alone many dozens): the same idea, a point in a space of hundreds of dimensions. Ask: what does a straight line between two keys in parameter space look like for the arm? (Each joint turns at a steady rate; the hand does not move on a straight line.)`,
});
