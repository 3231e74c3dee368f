import { messages } from '../../i18n';

/** The words of slide `exercises`'s demo (English, the source). */
export default messages('slides/exercises/demo-text', {
  notTried: 'not tried yet',
  solved: (tries: number) => `solved (${tries} ${tries === 1 ? 'try' : 'tries'})`,
  shown: (tries: number) => `solution shown (${tries} ${tries === 1 ? 'try' : 'tries'})`,
  notSolved: (tries: number) => `not solved yet (${tries} ${tries === 1 ? 'try' : 'tries'})`,
  intro: 'Each exercise checks itself: set the slide, press Check, read why. A hint comes after a wrong try.',
  show: 'Show',
  shows: { all: 'all', open: 'not solved yet', solved: 'solved' },
  exercise: 'Exercise',
  exerciseValue: (i: number, title: string) => `${i}. ${title}`,
  caption: 'The exercises along the lecture',
  noneSolved: 'None solved yet.',
  allSolved: 'All solved.',
  hintFor: (title: string, hint: string) => `Hint for “${title}”: ${hint}`,
  summary: (solved: number, total: number) => `${solved} of ${total} exercises solved in this session.`,
  describe: (total: number, solved: number, at: number) =>
    `A line of ${total} dots, one per exercise in lecture order; ${solved} filled (solved); exercise ${at} ringed.`,
});
