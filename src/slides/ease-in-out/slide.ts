import { int } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export const MAX_FRAMES = 40;

export default defineSlide({
  id: 'ease-in-out',
  text,
  params: {
    frames: int(12, 4, MAX_FRAMES, 'frames'),
  },
});
