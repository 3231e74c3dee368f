import { messages } from '../../i18n';

/** What the deck shows of slide `speed-curve-designer` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/speed-curve-designer/text', {
  title: 'Design Your Own Speed Curve',
  notes: `Beyond the lecture: any increasing s(t) from (0, 0) to (1, 1) is a speed curve. Here a monotone cubic runs through points you place, so the distance never runs backwards.

Drag the points on the s(t) plot: the marks on the path and the moving object follow at once. Add a point, make a flat stretch (the object pauses), make a steep one (it dashes). Delete a point with the button or the Delete key on a focused point. Export the curve as JSON to use it elsewhere.

Pin the ends ("starts at rest", "stops at rest") to design a true ease: v(0) = 0, v(1) = 0. Pick a preset: the lecture's eases, and the names animators know (easeInOutQuad is the parabolic ease with t1 = t2 = ½, easeInOutSine is the sine ease). The race runs your curve against the sine and the parabolic ease on the same path.

Look at a(t): the monotone cubic is only C¹, so v has a corner at every point you place and a jumps there (each step labelled). More points do not smooth it: they add jumps.

Ask: what does a flat piece of s(t) mean for the object? And a steep one? (Standing still; moving fast. The slope is the velocity, shown below.)`,
});
