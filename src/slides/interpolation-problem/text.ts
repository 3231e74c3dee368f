import { messages } from '../../i18n';

/** What the deck shows of slide `interpolation-problem` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/interpolation-problem/text', {
  title: 'Interpolation',
  notes: `How do we interpolate between keys? The same six keys, two ways. On the left the result we want: a smooth path through every key. On the right a result we do not want: straight lines kink at every key (the object jerks there), and one high-degree polynomial through all keys overshoots and wiggles between them.

Drag a key in either panel: both follow, and both objects move on the same clock. Switch the undesired result between linear and the degree-5 Lagrange polynomial. Drag the last key and watch the polynomial swing at the far end too.

Ask first: which would an animator want, and what is wrong with the other? Then reveal: we need a smooth interpolation with user control. That is the rest of today's lecture.`,
});
