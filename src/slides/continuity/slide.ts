import { attemptParams } from '../kit/exercise/params';
import { choice, num, points } from '../kit/schema';
import { defineSlide } from '../types';
import text from './text';

export type Pts = number[][];
export const PRESETS: Record<string, { start: Pts; theta: number; k2: number; b: Pts }> = {
  none: {
    start: [[0.3, 0.35]],
    theta: 40,
    k2: -1,
    b: [
      [0.25, 0.3],
      [0.9, 0.9],
      [1.4, 0.2],
    ],
  },
  C0: {
    start: [[0, 0]],
    theta: 55,
    k2: -1,
    b: [
      [0, 0],
      [0.3, 0.8],
      [1.3, 0.5],
    ],
  },
  C1: {
    start: [[0, 0]],
    theta: 0,
    k2: -1,
    b: [
      [0, 0],
      [0.7, -0.5],
      [1.2, 0.6],
    ],
  },
  C2: {
    start: [[0, 0]],
    theta: 0,
    k2: 1,
    b: [
      [0, 0],
      [0.7, -0.5],
      [1.2, -1.6],
    ],
  },
};

export default defineSlide({
  id: 'continuity',
  text,
  steps: 1,
  params: {
    start: points([[0, 0]], { min: -1.5, max: 1.5, minLength: 1, maxLength: 1, label: 'start of arc 2' }),
    theta: num(0, -90, 90, 1, 'tangent of arc 2 (degrees)'),
    k2: num(-1, -2, 2, 0.05, 'curvature of arc 2'),
    b: points(PRESETS.C1!.b, {
      min: -2.5,
      max: 2.5,
      minLength: 3,
      maxLength: 3,
      label: 'controls of cubic 2',
    }),
    guess: choice('', ['', 'C1', 'C2'] as const, 'your prediction'),
    ...attemptParams(),
  },
});
