import type { Mode } from './mode';
import { REVEAL_KEYS_OFF } from './help';
import { keyBelongsToControl } from './keyboard';

/** The slide size: 16:9 on a projector, 9:16 on a portrait screen (stacked panels). */
export function slideSize(portrait: boolean): { width: number; height: number } {
  return portrait ? { width: 1080, height: 1920 } : { width: 1920, height: 1080 };
}

/** A viewport clearly taller than wide gets the portrait slide. */
export function isPortrait(): boolean {
  return window.innerHeight > window.innerWidth * 1.15;
}

/** The empty border reveal keeps around the scaled slide, as a fraction of the window. */
export function marginFor(mode: Mode): number {
  return mode === 'embed' ? 0.02 : 0.04;
}

/** reveal.js's configuration for a mode: what it draws, which keys it takes, and what it leaves to us. */
export function revealOptions(mode: Mode, openSpeaker: () => void, reflow = false): Record<string, unknown> {
  return {
    // A printed page is always the 16:9 slide, whatever the shape of the window it was printed from.
    ...slideSize(mode !== 'print' && isPortrait()),
    // A reflowing layout (layout-mode.ts) is at native CSS size: reveal neither sizes nor scales it.
    disableLayout: reflow,
    margin: marginFor(mode),
    minScale: 0.05,
    maxScale: 4,
    // The permalink is ours (location.ts): reveal neither reads nor writes the URL.
    hash: false,
    history: false,
    respondToHashChanges: false,
    controls: mode !== 'embed',
    // Not the bouncing "next" arrow: its CSS animation runs for 100 s after every load until the
    // first navigation by key or arrow, and restyles the page in every frame of every slide
    // (the drag and play measurements of `npm run perf` each carried a style recalc per frame).
    controlsTutorial: false,
    progress: mode !== 'embed',
    slideNumber: mode === 'deck' ? 'c/t' : false,
    center: false,
    transition: 'none',
    backgroundTransition: 'none',
    embedded: mode === 'embed' || mode === 'speaker',
    // reveal's postMessage API checks no origin (CVE-2020-8127): off.
    postMessage: false,
    postMessageEvents: false,
    help: true,
    overview: mode !== 'embed',
    touch: true,
    view: mode === 'print' ? 'print' : null,
    // Not reveal's scroll view on phones: a portrait phone gets a 1080x1920 slide with stacked panels.
    scrollActivationWidth: 0,
    pdfSeparateFragments: false,
    // One page per slide: a slide that overflows is clipped, never continued on a second page.
    pdfMaxPagesPerSlide: 1,
    keyboardCondition: (e: KeyboardEvent) => {
      if (keyBelongsToControl(e)) return false;
      // Embedded: keys only while the frame has focus (a page scrolled past must not turn it).
      return mode !== 'embed' || document.hasFocus();
    },
    // S: our speaker view; reveal's aliases that clash with the demo keys, off (help.ts).
    keyboard: { ...REVEAL_KEYS_OFF, 83: mode === 'deck' ? openSpeaker : () => undefined },
    plugins: [],
  };
}
