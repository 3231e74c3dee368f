import { katexReady, type SharedRenderer } from '../scene/host';
import type { ParamSpec } from '../slides/kit/schema';
import { formatHash } from './codec';
import { defaults } from './values';
import type { Slide } from '../slides/types';
import { Mounted } from './mount';

/**
 * Print / PDF: reveal lays every slide out as a page; each demo is mounted in turn, drawn at its
 * resting state with every step shown, left as a picture, and its GPU resources given back, so
 * one WebGL context serves the whole print.
 */
export async function printAll(
  slides: readonly Slide<ParamSpec>[],
  bodies: Map<string, HTMLElement>,
  shared: SharedRenderer | null,
): Promise<void> {
  await katexReady();
  await pagesLaidOut(slides.length);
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
    await new Promise((r) => requestAnimationFrame(r)); // let layout settle
    for (const p of m.stage.panels) p.fit();
    m.stage.snapshot();
    m.dispose(true);
  }
}

/** Reveal lays the print pages out after its ready event; pictures taken before would be mis-sized. */
async function pagesLaidOut(count: number): Promise<void> {
  const frame = (): Promise<number> => new Promise((r) => requestAnimationFrame(r));
  for (let i = 0; i < 300 && document.querySelectorAll('.pdf-page').length < count; i++) await frame();
  await frame();
  await frame();
}
