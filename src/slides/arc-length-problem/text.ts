import { messages } from '../../i18n';

/** What the deck shows of slide `arc-length-problem` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/arc-length-problem/text', {
  title: 'Arc Length Reparameterization',
  notes: `To move at a speed we choose, we reparametrize the space curve by arc length. Two problems: given u1 and u2, find arclength(u1, u2); and the inverse, given an arc length s and u1, find u2 such that arclength(u1, u2) = s.

The arc length is the integral of the speed |P′(u)|: the shaded area under the plot. For most curves (B-splines, our Catmull-Rom) this integral has no closed form. Slide u1 and u2 and compare the precise value with two naive guesses: the straight chord, and (u2 − u1)·L, which pretends the parametrization is uniform. Then switch to the inverse problem and slide s.

Ask: when is the chord a good guess? (When the piece is short or nearly straight; it always underestimates.) And when is (u2 − u1)·L right? (Only where the speed is constant, which it almost never is.)`,
});
