import type { Slide } from '../slides/types';
import type { ParamSpec } from '../slides/kit/schema';

/**
 * The speaker view's side panel: notes, the next slide, and a timer. The current slide beside it
 * is the live demo itself, mirrored with the audience window (sync.ts).
 */
export interface SpeakerPanel {
  el: HTMLElement;
  show(current: Slide<ParamSpec>, next: Slide<ParamSpec> | null): void;
}

export function buildSpeakerPanel(): SpeakerPanel {
  const el = document.createElement('aside');
  el.className = 'speaker-panel';
  const timer = document.createElement('div');
  timer.className = 'speaker-timer';
  const clock = document.createElement('output');
  clock.setAttribute('aria-label', 'elapsed time');
  const reset = document.createElement('button');
  reset.type = 'button';
  reset.textContent = 'Restart timer';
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
  notesHead.textContent = 'Notes';
  const notes = document.createElement('div');
  notes.className = 'notes-body';
  const nextHead = document.createElement('h3');
  nextHead.textContent = 'Next';
  const next = document.createElement('div');
  next.className = 'speaker-next';
  el.append(timer, notesHead, notes, nextHead, next);
  return {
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
      next.textContent = upcoming ? upcoming.title : 'End of the lecture';
    },
  };
}
