import { katexReady, type SharedRenderer } from '../../scene/host';
import type { ParamSpec } from '../../slides/kit/schema';
import { formatHash } from '../url/codec';
import { defaults } from '../state/values';
import type { Slide } from '../../slides/types';
import { Mounted } from '../state/mount';
import { freezeControls } from './values';
import text from '../text';

/** `?print-pdf&notes`: each page carries the slide's speaker notes beneath it (reveal's showNotes idea). */
export function printWithNotes(search: string): boolean {
  return search
    .replace(/^\?/, '')
    .split('&')
    .some((w) => w.split('=')[0]!.toLowerCase() === 'notes');
}

/** Height of the notes strip under a slide on a page of `?print-pdf&notes`, in slide pixels. */
export const NOTES_HEIGHT = 520;

/**
 * Print / PDF: reveal lays every slide out as a page; each demo is mounted in turn, drawn at its
 * resting state with every step shown, its controls written out as text, and left as a still
 * copy (pictures, handles, labels, formulas) once the live demo and its GPU resources are given
 * back, so one WebGL context serves the whole print.
 */
export async function printAll(
  slides: readonly Slide<ParamSpec>[],
  bodies: Map<string, HTMLElement>,
  shared: SharedRenderer | null,
  notes = false,
): Promise<void> {
  await katexReady();
  await pagesLaidOut(slides.length);
  if (notes) addNotes(slides, bodies);
  for (const slide of slides) {
    const body = bodies.get(slide.id);
    if (!body) continue;
    const m = new Mounted(slide, await slide.load(), body, {
      shared,
      initial: defaults(slide.params),
      print: true,
      embed: false,
      reducedMotion: true,
      step: slide.steps ?? 0,
      requestStep: () => undefined,
      href: (id) => formatHash(id, ''),
      announce: () => undefined,
      onChange: () => undefined,
    });
    // Text first: the boxes take their printed size, then the pictures are drawn at it.
    freezeControls(body);
    await frame(); // let layout settle
    for (const p of m.stage.panels) p.fit();
    m.stage.snapshot();
    const still = [...body.childNodes].map((n) => n.cloneNode(true));
    m.dispose();
    body.replaceChildren(...still);
  }
}

const frame = (): Promise<number> => new Promise((r) => requestAnimationFrame(r));

/** Reveal lays the print pages out after its ready event; pictures taken before would be mis-sized. */
async function pagesLaidOut(count: number): Promise<void> {
  for (let i = 0; i < 300 && document.querySelectorAll('.pdf-page').length < count; i++) await frame();
  await frame();
  await frame();
}

/**
 * Each page grows by the notes strip and gets the slide's notes in it; the paper grows with it
 * (a second @page rule, after reveal's, wins).
 */
function addNotes(slides: readonly Slide<ParamSpec>[], bodies: Map<string, HTMLElement>): void {
  let pageHeight = 0;
  for (const slide of slides) {
    const page = bodies.get(slide.id)?.closest<HTMLElement>('.pdf-page');
    if (!page) continue;
    pageHeight ||= page.offsetHeight + NOTES_HEIGHT;
    page.style.height = `${pageHeight}px`;
    const box = document.createElement('div');
    box.className = 'print-notes';
    box.style.height = `${NOTES_HEIGHT}px`;
    const head = document.createElement('h3');
    head.textContent = text.print.notes;
    box.append(head);
    for (const para of slide.notes.split(/\n\s*\n/)) {
      if (!para.trim()) continue;
      const p = document.createElement('p');
      p.textContent = para.trim();
      box.append(p);
    }
    page.append(box);
  }
  const width = Math.round(document.body.getBoundingClientRect().width);
  const style = document.createElement('style');
  style.textContent = `@page { size: ${width}px ${pageHeight}px; margin: 0; }`;
  document.head.append(style);
  document.body.style.height = `${pageHeight}px`;
}
