import type { Slide } from '../../slides/types';
import type { ParamSpec } from '../../slides/kit/schema';
import { el } from '../present/dom';
import text from '../text';

/**
 * The speaker view's side panel: notes, the next slide, and a timer. The current slide beside it
 * is the live demo itself, mirrored with the audience window (sync.ts).
 */
export interface SpeakerPanel {
  el: HTMLElement;
  show(current: Slide<ParamSpec>, next: Slide<ParamSpec> | null): void;
  /**
   * The next slide as a picture: a still copy of its body's children (deck/present/overview.ts), or null
   * for its title only, and `layout`, the body's own classes and inline style (`split`, a column)
   * that its demo gave it when mounted.
   */
  nextPicture(id: string, body: Node[] | null, layout?: { className: string; style: string }): void;
}

/** The slide size the next slide's still copy is laid out at, before it is scaled into the panel. */
const SLIDE_W = 1920;
const SLIDE_H = 1080;

export function buildSpeakerPanel(): SpeakerPanel {
  const panel = el('aside', 'speaker-panel');
  const timer = el('div', 'speaker-timer');
  const clock = el('output');
  clock.setAttribute('aria-label', 'elapsed time');
  const reset = el('button', undefined, text.speaker.restartTimer);
  reset.type = 'button';
  let t0 = Date.now();
  reset.addEventListener('click', () => (t0 = Date.now()));
  timer.append(clock, reset);
  const tick = (): void => {
    const s = Math.floor((Date.now() - t0) / 1000);
    clock.textContent = `${String(Math.floor(s / 3600)).padStart(2, '0')}:${String(Math.floor(s / 60) % 60).padStart(2, '0')}:${String(s % 60).padStart(2, '0')}`;
  };
  tick();
  window.setInterval(tick, 1000);
  const notesHead = el('h3', undefined, text.speaker.notes);
  const notes = el('div', 'notes-body');
  const nextHead = el('h3', undefined, text.speaker.next);
  const next = el('div', 'speaker-next');
  // The next slide at slide size (its own stylesheets lay it out as in the deck), scaled to the panel.
  const view = el('div', 'speaker-next-view');
  view.setAttribute('aria-hidden', 'true');
  const frame = el('section', 'speaker-next-frame');
  frame.style.width = `${SLIDE_W}px`;
  frame.style.height = `${SLIDE_H}px`;
  view.append(frame);
  // Fitted whole at its own aspect: a slide wider or taller than the slide size (a wide matrix) is
  // scaled down further and centred, never clipped.
  const fit = (): void => {
    const w = Math.max(SLIDE_W, frame.scrollWidth);
    const h = Math.max(SLIDE_H, frame.scrollHeight);
    const k = Math.min(view.clientWidth / w, view.clientHeight / h);
    if (!(k > 0)) return;
    frame.style.width = `${w}px`;
    frame.style.height = `${h}px`;
    frame.style.transform = `translate(${(view.clientWidth - w * k) / 2}px, ${(view.clientHeight - h * k) / 2}px) scale(${k})`;
  };
  new ResizeObserver(fit).observe(view);
  let nextId = '';
  // Notes scroll in the room left between the timer and the next slide; the next slide stays in view.
  const notesBox = el('div', 'speaker-notes-box');
  notesBox.tabIndex = 0;
  notesBox.setAttribute('aria-label', text.speaker.notes);
  notesBox.append(notes);
  const nextBox = el('div', 'speaker-next-box');
  nextBox.append(nextHead, next, view);
  panel.append(timer, notesHead, notesBox, nextBox);
  return {
    nextPicture(id, body, layout) {
      if (id !== nextId) return; // the deck moved on meanwhile
      const title = el('h2', undefined, next.textContent ?? '');
      const content = el('div', layout?.className || 'slide-body');
      content.style.cssText = layout?.style ?? '';
      content.append(...(body ?? []));
      frame.dataset.slide = id;
      frame.style.width = `${SLIDE_W}px`; // laid out at the slide size first, then measured
      frame.style.height = `${SLIDE_H}px`;
      frame.replaceChildren(title, content);
      view.hidden = !body;
      fit();
    },
    el: panel,
    show(current, upcoming) {
      notes.replaceChildren(
        ...current.notes
          .split(/\n\s*\n/)
          .filter((p) => p.trim())
          .map((p) => el('p', undefined, p.trim())),
      );
      next.textContent = upcoming ? upcoming.title : text.speaker.end;
      nextId = upcoming?.id ?? '';
      if (frame.dataset.slide !== nextId) {
        frame.replaceChildren();
        view.hidden = true;
      }
    },
  };
}
