import type { ParamSpec } from '../../slides/kit/schema';
import type { Slide } from '../../slides/types';
import { formatHash } from '../url/codec';
import { el } from '../present/dom';
import { noteBlocks, type NoteBlock } from './notes';
import './study.css';
import deckText from '../text';
import studyText from './text';
import { langWord } from '../lang/lang';
import { languageSwitch } from '../lang/switch';

/** The lecture's title, the study page's one h1. */
export const LECTURE_TITLE = deckText.lectureTitle;

export interface StudyPage {
  /** Per slide id: its section, and the body its demo mounts into. */
  sections: Map<string, HTMLElement>;
  bodies: Map<string, HTMLElement>;
  /** The link that switches back to the slides (its href follows the reading position). */
  slidesLink: HTMLAnchorElement;
  /** The table of contents' link per slide (aria-current follows the reading position). */
  tocLinks: Map<string, HTMLAnchorElement>;
}

/**
 * The study view's DOM: a header (the lecture's h1 and the switch back to the slides), a nav with
 * the table of contents, and in the page's main landmark one section per slide in lecture order:
 * its h2, the body its demo mounts into, and its notes as prose with the questions for the room.
 */
export function buildStudyPage(slides: readonly Slide<ParamSpec>[], main: HTMLElement): StudyPage {
  const t = studyText;
  const header = el('header', 'study-header');
  const h1 = el('h1', 'study-title', deckText.lectureTitle);
  const slidesLink = el('a', 'study-switch', t.switchToSlides);
  const lang = langWord(location.search);
  slidesLink.href = `?view=slides${lang ? `&${lang}` : ''}`;
  const skip = el('a', 'study-skip', t.skip);
  skip.href = `#${main.id || 'deck'}`;
  skip.addEventListener('click', (e) => {
    e.preventDefault();
    main.focus();
  });
  const intro = el('p', 'study-intro', t.intro);
  header.append(skip, h1, intro, slidesLink, languageSwitch());

  const nav = el('nav', 'study-toc');
  nav.setAttribute('aria-label', t.contents);
  // Folded on a phone (41 lines before the first slide), open on a wide screen.
  const box = el('details', 'study-toc-box');
  box.open = window.matchMedia?.('(min-width: 900px)').matches ?? true;
  const summary = el('summary');
  const navTitle = el('h2', 'study-toc-title', t.contents);
  navTitle.id = 'study-toc-title';
  summary.append(navTitle, el('span', 'study-toc-count', t.slideCount(slides.length)));
  const list = el('ol');
  box.append(summary, list);
  nav.append(box);

  main.tabIndex = -1;
  main.classList.add('study-main');
  main.removeAttribute('aria-label');
  main.setAttribute('aria-labelledby', 'study-lecture-label');
  const label = el('span', 'sr-only', t.lectureLabel(deckText.lectureTitle));
  label.id = 'study-lecture-label';
  main.append(label);

  const sections = new Map<string, HTMLElement>();
  const bodies = new Map<string, HTMLElement>();
  const tocLinks = new Map<string, HTMLAnchorElement>();
  slides.forEach((s, i) => {
    const section = el('section', 'study-slide');
    section.dataset.slide = s.id;
    section.setAttribute('aria-labelledby', `study-h-${s.id}`);
    const h2 = el('h2', 'study-slide-title');
    h2.id = `study-h-${s.id}`;
    h2.tabIndex = -1;
    // The number is part of the name: two slides share a title ("Speed Control"), sections must not.
    const num = el('span', 'study-slide-number');
    num.append(
      el('span', 'sr-only', t.slide),
      document.createTextNode(`${i + 1}`),
      el('span', 'sr-only', ': '),
    );
    h2.append(num, document.createTextNode(s.title));
    const body = el('div', 'slide-body study-body');
    body.setAttribute('data-prevent-swipe', '');
    const notes = el('div', 'study-notes');
    for (const [j, b] of noteBlocks(s.notes).entries()) notes.append(block(b, `${s.id}-${j}`));
    section.append(h2, body, notes);
    main.append(section);
    sections.set(s.id, section);
    bodies.set(s.id, body);

    const li = el('li');
    const a = el('a', undefined, s.title);
    a.href = formatHash(s.id, '');
    li.append(a);
    list.append(li);
    tocLinks.set(s.id, a);
  });
  const end = el('footer', 'study-footer');
  const top = el('a', undefined, t.backToContents);
  top.href = '#study-toc-title';
  top.addEventListener('click', (e) => {
    e.preventDefault();
    box.open = true;
    summary.focus();
    summary.scrollIntoView();
  });
  end.append(top);

  main.before(header, nav);
  main.after(end);
  return { sections, bodies, slidesLink, tocLinks };
}

/** One paragraph of notes: prose, or the questions for the room with their answers behind a button. */
function block(b: NoteBlock, key: string): HTMLElement {
  const t = studyText;
  if (b.kind === 'prose') return el('p', undefined, b.text);
  const box = el('div', 'study-ask');
  if (b.before) box.append(el('p', undefined, b.before));
  b.questions.forEach((q, k) => {
    const item = el('div', 'study-question');
    const label = el('p', 'study-q');
    label.append(el('span', 'study-q-tag', t.question), document.createTextNode(q.question));
    item.append(label);
    if (q.answer !== null) {
      const answer = el('p', 'study-answer', q.answer);
      answer.id = `study-a-${key}-${k}`;
      answer.hidden = true;
      const button = el('button', 'study-reveal', t.showAnswer);
      button.type = 'button';
      button.setAttribute('aria-expanded', 'false');
      button.setAttribute('aria-controls', answer.id);
      button.addEventListener('click', () => {
        const open = answer.hidden;
        answer.hidden = !open;
        button.setAttribute('aria-expanded', String(open));
        button.textContent = open ? t.hideAnswer : t.showAnswer;
      });
      item.append(button, answer);
    }
    box.append(item);
  });
  if (b.after) box.append(el('p', undefined, b.after));
  return box;
}
