import { languageSwitch } from '../lang/switch';
import deckText from '../text';

/** The small bar under each slide: Reset, Copy link, Copy embed code (or, embedded, a way out). */
export interface ChromeActions {
  reset(): void;
  link(): string;
  embedCode(): string;
  fullLecture(): string;
  /** This slide's state as JSON: the permalink's fields and values (what clampParams accepts back). */
  json?(): string;
  /** This slide in the study view (the whole lecture as one page), if the toolbar offers it. */
  study?(): string;
}

export function slideToolbar(embed: boolean, a: ChromeActions): HTMLElement {
  const bar = document.createElement('div');
  bar.className = 'slide-toolbar';
  bar.setAttribute('data-prevent-swipe', '');
  const button = (label: string, title: string, fn: () => void): HTMLButtonElement => {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = label;
    b.title = title;
    b.addEventListener('click', fn);
    bar.append(b);
    return b;
  };
  const t = deckText.toolbar;
  button(t.reset, t.resetTitle, () => a.reset());
  if (embed) {
    const open = document.createElement('a');
    open.className = 'open-full';
    open.textContent = t.openFull;
    open.target = '_blank';
    open.rel = 'noopener';
    open.addEventListener('pointerenter', () => (open.href = a.fullLecture()));
    open.addEventListener('focus', () => (open.href = a.fullLecture()));
    open.href = a.fullLecture();
    bar.append(open);
    if (a.study) {
      const study = document.createElement('a');
      study.className = 'open-study';
      study.textContent = t.readAsPage;
      study.title = t.readAsPageTitle;
      study.target = '_blank';
      study.rel = 'noopener';
      const follow = (): void => void (study.href = a.study!());
      study.addEventListener('pointerenter', follow);
      study.addEventListener('focus', follow);
      follow();
      bar.append(study);
    }
  } else {
    const copyLink = button(t.copyLink, t.copyLinkTitle, () => void copy(a.link(), copyLink));
    const copyEmbed = button(t.copyEmbed, t.copyEmbedTitle, () => void copy(a.embedCode(), copyEmbed));
    if (a.json) {
      const copyJson = button(t.copyState, t.copyStateTitle, () => void copy(a.json!(), copyJson));
    }
    bar.append(languageSwitch());
  }
  return bar;
}

async function copy(text: string, from: HTMLElement): Promise<void> {
  const label = from.textContent ?? '';
  try {
    await navigator.clipboard.writeText(text);
    from.textContent = deckText.toolbar.copied;
  } catch {
    // No clipboard (insecure context, sandbox): show the text selected, for Ctrl+C.
    window.prompt(deckText.toolbar.copyThis, text);
  }
  setTimeout(() => (from.textContent = label), 1500);
}

/**
 * An embed's Back and Next through the slide's reveal steps (question, then answer): a course page
 * has no arrows and a reader no reason to know about →.
 */
export function stepButtons(
  steps: number,
  o: { step(): number; stepTo(step: number): void; onStep(cb: (s: number) => void): void },
): HTMLElement {
  const group = document.createElement('div');
  group.className = 'step-buttons';
  group.setAttribute('role', 'group');
  const t = deckText.steps;
  group.setAttribute('aria-label', t.group);
  const make = (text: string, label: string, to: () => number): HTMLButtonElement => {
    const b = document.createElement('button');
    b.type = 'button';
    b.textContent = text;
    b.setAttribute('aria-label', label);
    b.addEventListener('click', () => o.stepTo(to()));
    group.append(b);
    return b;
  };
  const back = make(t.back, t.backAria, () => Math.max(0, o.step() - 1));
  const where = document.createElement('span');
  where.className = 'step-where';
  group.insertBefore(where, null);
  const next = make(t.next, t.nextAria, () => Math.min(steps, o.step() + 1));
  const show = (s: number): void => {
    back.disabled = s <= 0;
    next.disabled = s >= steps;
    where.textContent = t.where(s + 1, steps + 1);
  };
  o.onStep(show);
  show(o.step());
  return group;
}

/** The line the deck adds to reveal's help (?): the study view, where the whole lecture is one page. */
export function studyHelpLine(href: string): HTMLElement {
  const p = document.createElement('p');
  p.className = 'help-study';
  const a = document.createElement('a');
  a.href = href;
  a.textContent = deckText.studyLink;
  p.append(a, document.createTextNode(deckText.studyLinkTail));
  return p;
}
