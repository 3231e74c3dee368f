import type { Mode } from '../url/mode';
import { REVEAL_KEYS_OFF } from './help';
import { keyBelongsToControl } from './keyboard';
import { marginFor, SLIDE_HEIGHT, SLIDE_WIDTH } from '../layout/layout-mode';

/** reveal.js's configuration for a mode: what it draws, which keys it takes, and what it leaves to us. */
export function revealOptions(mode: Mode, openSpeaker: () => void, reflow = false): Record<string, unknown> {
  return {
    // Always the 16:9 slide: a window far from 16:9 (a portrait phone) reflows instead (layout-mode.ts).
    width: SLIDE_WIDTH,
    height: SLIDE_HEIGHT,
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
    // Not reveal's scroll view on phones: a phone reflows the slide itself (layout/reflow.ts).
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
