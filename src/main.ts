import 'reveal.js/reveal.css';
import './styles/tokens.css';
import './styles/deck.css';
import './styles/embed.css';
import './styles/speaker.css';
import './styles/print.css';
import { startDeck } from './deck/deck';
import { modeFromSearch } from './deck/mode';
import { registerOffline } from './deck/offline';
import { opensStudy } from './deck/study-route';

// The study view when asked for (?view=study), and on a phone unless the slides are asked for; a
// chunk of its own, so that the deck's first download and every embed carry none of it.
const screen = { width: window.innerWidth, height: window.innerHeight, coarse: window.matchMedia?.('(pointer: coarse)').matches ?? false };
// Started once: from disk, a browser that does run module scripts there (Firefox, for files of
// one folder) would otherwise also start the classic build that public/file-boot.js loads.
const flag = window as unknown as { __keyframingStarted?: boolean };
if (!flag.__keyframingStarted) {
  flag.__keyframingStarted = true;
  if (opensStudy(location.search, modeFromSearch(location.search), screen)) void import('./deck/study').then((m) => m.startStudy());
  else startDeck();
}

// Offline after one visit (http(s) only; a file:// page has no service worker).
registerOffline();
