import 'reveal.js/reveal.css';
import './styles/tokens.css';
import './styles/deck.css';
import './styles/embed.css';
import './styles/speaker.css';
import './styles/print.css';
import { startDeck } from './deck/deck';

startDeck();
