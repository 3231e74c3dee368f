import type { ParamSpec } from '../../slides/kit/schema';
import type { Slide } from '../../slides/types';

/**
 * The reveal.js DOM of the deck: one `<section>` per slide with its title and an empty body the
 * slide mounts into when shown, and one hidden fragment per reveal step (question, then answer).
 */
export function buildSections(slides: readonly Slide<ParamSpec>[]): {
  reveal: HTMLElement;
  bodies: Map<string, HTMLElement>;
} {
  const reveal = document.createElement('div');
  reveal.className = 'reveal';
  const slidesEl = document.createElement('div');
  slidesEl.className = 'slides';
  reveal.append(slidesEl);
  const bodies = new Map<string, HTMLElement>();
  for (const s of slides) {
    const section = document.createElement('section');
    section.dataset.slide = s.id;
    section.setAttribute('aria-label', s.title);
    const h = document.createElement('h2');
    h.textContent = s.title;
    const body = document.createElement('div');
    body.className = 'slide-body';
    section.append(h, body);
    for (let i = 0; i < (s.steps ?? 0); i++) {
      const f = document.createElement('span');
      f.className = 'fragment step-marker';
      f.setAttribute('aria-hidden', 'true');
      section.append(f);
    }
    slidesEl.append(section);
    bodies.set(s.id, body);
  }
  return { reveal, bodies };
}

/**
 * The deck's one live region: short messages ("Slide 3 of 41: …", "Undone"), each spoken once.
 * A message asked for within the same frame as another replaces it only if it is not a notice
 * the student must hear (`urgent`).
 */
export function announcer(host: HTMLElement): (text: string, urgent?: boolean) => void {
  const el = document.createElement('div');
  el.className = 'sr-only';
  el.setAttribute('aria-live', 'polite');
  el.id = 'announcer';
  host.append(el);
  let frame = 0;
  let urgentDue = false;
  return (text, urgent = false) => {
    if (frame && urgentDue && !urgent) return;
    urgentDue = urgent;
    el.textContent = '';
    cancelAnimationFrame(frame);
    // A fresh text node each time, so the same words are spoken again.
    frame = requestAnimationFrame(() => {
      frame = 0;
      urgentDue = false;
      el.textContent = text;
    });
  };
}
