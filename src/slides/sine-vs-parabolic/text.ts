import { messages } from '../../i18n';

/** What the deck shows of slide `sine-vs-parabolic` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/sine-vs-parabolic/text', {
  title: 'Sine vs Parabolic Ease',
  notes: `The same path, two speed curves, one clock: the sine ease on top, the parabolic ease below. Both start and stop at rest and both cover the whole path in the same time.

Predict first: the two objects look alike, so how far apart do they get? (Under 5 %: at most 1.3 % of the path at t = 0.36 with the defaults. The gap plot appears with the answer.)

Play it and watch the two objects: they are never far apart, yet the plots differ. The parabolic one accelerates at a constant rate and cruises; the sine one never cruises. Read the peaks: with t1 = 0.3, t2 = 0.7 the parabolic ease has the lower top speed and the lower peak acceleration. Drag t1 and t2 to make the cruise short or the ramps steep and see which measure the sine wins.

Ask: for which t1, t2 does the parabolic ease reach exactly the sine's top speed π/2? (v0 = 2/(1 + t2 − t1) = π/2 when t2 − t1 = 4/π − 1 ≈ 0.27.)`,
});
