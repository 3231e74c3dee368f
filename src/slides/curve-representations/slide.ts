import { int, num, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export default defineSlide({
  id: 'curve-representations',
  text,
  params: {
    x: num(0.6, -1.3, 1.3, 0.01, 'explicit x'),
    probe: points([[0.55, 0.45]], { min: -1.4, max: 1.4, minLength: 1, maxLength: 1, label: 'probe point' }),
    n: int(16, 4, 48, 'points generated per turn'),
  },
});
