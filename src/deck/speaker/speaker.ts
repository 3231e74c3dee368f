import type { Slide } from '../../slides/types';
import type { ParamSpec } from '../../slides/kit/schema';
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
  const el = document.createElement('aside');
  el.className = 'speaker-panel';
  const timer = document.createElement('div');
  timer.className = 'speaker-timer';
  const clock = document.createElement('output');
  clock.setAttribute('aria-label', 'elapsed time');
  const reset = document.createElement('button');
  reset.type = 'button';
  reset.textContent = text.speaker.restartTimer;
  let t0 = Date.now();
  reset.addEventListener('click', () => (t0 = Date.now()));
  timer.append(clock, reset);
  const tick = (): void => {
    const s = Math.floor((Date.now() - t0) / 1000);
    clock.textContent = `${String(Math.floor(s / 3600)).padStart(2, '0')}:${String(Math.floor(s / 60) % 60).padStart(2, '0')}:${String(s % 60).padStart(2, '0')}`;
  };
  tick();
  window.setInterval(tick, 1000);
  const notesHead = document.createElement('h3');
  notesHead.textContent = text.speaker.notes;
  const notes = document.createElement('div');
  notes.className = 'notes-body';
  const nextHead = document.createElement('h3');
  nextHead.textContent = text.speaker.next;
  const next = document.createElement('div');
  next.className = 'speaker-next';
  // The next slide at slide size (its own stylesheets lay it out as in the deck), scaled to the panel.
  const view = document.createElement('div');
  view.className = 'speaker-next-view';
  view.setAttribute('aria-hidden', 'true');
  const frame = document.createElement('section');
  frame.className = 'speaker-next-frame';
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
  const notesBox = document.createElement('div');
  notesBox.className = 'speaker-notes-box';
  notesBox.tabIndex = 0;
  notesBox.setAttribute('aria-label', text.speaker.notes);
  notesBox.append(notes);
  const nextBox = document.createElement('div');
  nextBox.className = 'speaker-next-box';
  nextBox.append(nextHead, next, view);
  el.append(timer, notesHead, notesBox, nextBox);
  return {
    nextPicture(id, body, layout) {
      if (id !== nextId) return; // the deck moved on meanwhile
      const title = document.createElement('h2');
      title.textContent = next.textContent;
      const content = document.createElement('div');
      content.className = layout?.className || 'slide-body';
      content.style.cssText = layout?.style ?? '';
      content.append(...(body ?? []));
      frame.dataset.slide = id;
      frame.style.width = `${SLIDE_W}px`; // laid out at the slide size first, then measured
      frame.style.height = `${SLIDE_H}px`;
      frame.replaceChildren(title, content);
      view.hidden = !body;
      fit();
    },
    el,
    show(current, upcoming) {
      notes.replaceChildren(
        ...current.notes
          .split(/\n\s*\n/)
          .filter((p) => p.trim())
          .map((p) => {
            const para = document.createElement('p');
            para.textContent = p.trim();
            return para;
          }),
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
