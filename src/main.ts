// First, where reveal.css was: the embed's runtime and its few rules of reveal.css (one-slide.css),
// which the deck's stylesheets below win ties over. reveal.js and reveal.css themselves are a chunk
// the deck, the speaker view and print fetch when they start (deck/present/runtime.ts); an embed needs neither.
import './deck/embed/one-slide';
import './styles/tokens.css';
import './styles/deck.css';
import './deck/embed/embed.css';
import './deck/speaker/speaker.css';
import './deck/print/print.css';
import { startDeck } from './deck/deck';
import { modeFromSearch } from './deck/url/mode';
import { registerOffline } from './deck/offline';
import { opensStudy } from './deck/url/study-route';
import { startLanguage } from './deck/lang/lang';
import text from './deck/text';

// The study view when asked for (?view=study), and on a phone unless the slides are asked for; a
// chunk of its own, so that the deck's first download and every embed carry none of it.
const screen = {
  width: window.innerWidth,
  height: window.innerHeight,
  coarse: window.matchMedia?.('(pointer: coarse)').matches ?? false,
};
// Started once: from disk, a browser that does run module scripts there (Firefox, for files of
// one folder) would otherwise also start the classic build that public/file-boot.js loads.
const flag = window as unknown as { __keyframingStarted?: boolean };
if (!flag.__keyframingStarted) {
  flag.__keyframingStarted = true;
  // The language first (?lang=, else the browser's): its catalogue, a chunk of its own, before
  // anything is built; English fetches nothing.
  void startLanguage().then(() => {
    if (opensStudy(location.search, modeFromSearch(location.search), screen))
      void import('./deck/study/study').then((m) => m.startStudy());
    else
      startDeck().catch(() => {
        // reveal.js is a chunk fetched when the deck starts (deck/present/runtime.ts): a network that drops it
        // (twice) leaves no slide to show, so say so rather than stay blank.
        const deck = document.getElementById('deck') ?? document.body;
        const p = document.createElement('p');
        p.setAttribute('role', 'alert');
        p.textContent = text.loadFailed;
        deck.replaceChildren(p);
      });
  });
}

// Offline after one visit (http(s) only; a file:// page has no service worker).
registerOffline();
