import { messages } from '../../i18n';

/** The study view's words (English, the source): a chunk of its own, like the study view. */
export default messages('deck/study/text', {
  switchToSlides: 'Switch to the slides',
  skip: 'Skip to the lecture',
  intro:
    'The whole lecture on one page: every slide with its live demo and the lecturer’s notes. Drag, play and change the demos as you read; each question for the class hides its answer until you ask for it.',
  contents: 'Contents',
  slideCount: (n: number) => `${n} slides`,
  lectureLabel: (title: string) => `${title}: the lecture`,
  slide: 'Slide ',
  backToContents: 'Back to the contents',
  question: 'Question for you',
  showAnswer: 'Show the answer',
  hideAnswer: 'Hide the answer',
  instead: 'Showing the whole lecture from the start.',
});
