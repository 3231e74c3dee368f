import { messages } from '../../i18n';

/** What the deck shows of slide `summary` without its demo: its title and speaker notes (English, the source). */
export default messages('slides/summary/text', {
  title: 'Summary: from Keys to In-betweens',
  notes: `The whole pipeline on one slide. The animator sets keys; a space curve (here Catmull-Rom) goes through them; an arc-length table turns distance into the curve parameter; a speed curve says how far along we are at each time; sampling it at equal times gives the in-betweens.

Drag a key: every later stage updates. Switch the speed curve between sine, parabolic and constant and watch the in-betweens (the dots) bunch or spread. Each stage is a link back to its slide.

Ask: which stage would you change to make the character pause halfway? (Only the speed curve: the path stays the same.) Readings: Parent, chapter 3 and appendix B; Igarashi, Moscovich and Hughes on spatial keyframing.`,
});
