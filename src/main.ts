import 'reveal.js/reveal.css';
import './styles/deck.css';
import { startDeck } from './deck/deck';

startDeck();
