import { messages } from '../../i18n';

/** What the deck shows of slide `procedures` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/procedures/text', {
  title: 'Keyframing Procedures',
  notes: `The whole procedure in one place. One: specify the keys; here by forward kinematics, setting each joint angle of the arm. Two: choose the type of interpolation. Three: choose the speed profile. Four: the computer generates the in-betweens, the faint copies.

Pick a key and move its sliders: all in-betweens update at once. Switch linear to Catmull-Rom and watch the hand's path lose its corners at the keys. Switch the speed to ease-in/out and watch the faint copies crowd together at the start and the end.

Ask: with Bézier, why does the arm never reach keys 2 and 3 exactly? (They are control points that pull the curve; it is an approximating curve.) And with Hermite flat tangents, what does the motion do at each key? (It stops.)`,
});
