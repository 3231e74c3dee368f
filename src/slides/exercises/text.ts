import { messages } from '../../i18n';

/** What the deck shows of slide `exercises` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/exercises/text', {
  title: 'Exercises',
  notes: `Every exercise of the deck on one page, in lecture order, each a link to its slide. An exercise checks itself: the student sets the slide's own controls, presses Check, and the deck computes right or wrong from the state, with the reason and, after a wrong try, a hint. Show solution moves the slide to a state that passes.

The dots along the line are the exercises; filled ones are solved in this session (kept while the tab is open). The slider points at one: its dot is ringed, its line marked, and its hint shown here.

Give the room one exercise per part: a curve (A C1 joint), the arc-length table (Enough samples), an ease (A quick stop).`,
});
