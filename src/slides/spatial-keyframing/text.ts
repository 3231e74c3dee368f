import { messages } from '../../i18n';

/** What the deck shows of slide `spatial-keyframing` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/spatial-keyframing/text', {
  title: 'Example: Spatial Keyframing',
  notes: `Igarashi, Moscovich and Hughes, "Spatial Keyframing for Performance-driven Animation", SCA 2005. Instead of attaching key poses to moments in time, attach each key pose to a position in 3-D: the four markers. Moving a cursor through space blends the poses, an interpolation in pose space (here radial basis functions, exact at each marker).

Drag the cursor (the handle in the left panel; orbit the view by dragging the background). At a marker the arm takes exactly that key pose; between markers it blends them. Press Record and move the cursor: the path is a performance. Press Play to play it back on the clock; the recorded path is in the permalink.

Ask: where is time in this method? (It comes from the performer's hand: the animator acts the motion out in real time instead of placing keys on a timeline.)`,
});
