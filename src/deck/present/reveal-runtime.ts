import Reveal from 'reveal.js';
import revealCss from 'reveal.js/reveal.css?inline';
import type { RuntimeClass } from './runtime';

/**
 * reveal.js with its stylesheet, a chunk the deck, the speaker view and print fetch (runtime.ts).
 * The stylesheet goes first in the cascade, where it was when the entry imported it: the deck's
 * own stylesheets (deck.css, reflow.css, the slides') win ties of specificity over it, as before.
 * A `<style>` (the page's CSP allows inline styles, which reveal sets anyway) rather than a
 * `<link>` a loader would append last; it is also what the file:// build (one script) needs.
 */
if (!document.querySelector('style[data-reveal-css]')) {
  const style = document.createElement('style');
  style.dataset.revealCss = '';
  style.textContent = revealCss;
  document.head.insertBefore(style, document.head.querySelector('link[rel="stylesheet"], style'));
}

/** reveal.js as the deck uses it: the type checks that it has every part of `DeckRuntime`. */
const RevealRuntime: RuntimeClass = Reveal;
export default RevealRuntime;
