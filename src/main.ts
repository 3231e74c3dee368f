import 'reveal.js/reveal.css';
import 'katex/dist/katex.min.css';
import './styles/deck.css';
import { startDeck } from './deck/deck';

startDeck();
