import { messages } from '../../i18n';

/** What the deck shows of slide `path-through-points` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/path-through-points/text', {
  title: 'Problem and Solution',
  notes: `The problem: generate a path through given points, passed at designated times, with smooth motion. The solution comes in three steps, and the rest of the lecture is about each of them.

Step through the three stages. One: a space curve through the points (here Catmull-Rom). The dots are frames at equal steps of the curve parameter u: see how unevenly they fall where the points are far apart. Two: distribute the frames evenly along the curve, by arc length. Three: speed control, varying the points in time; here an ease-in/ease-out that crowds frames at the start and end.

Drag a point far away in stage one and ask: why do the dots spread out there? (u is not distance: a segment gets the same share of u however long it is.)`,
});
