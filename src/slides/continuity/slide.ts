import { attemptParams } from '../kit/exercise/params';
import { choice, num, points } from '../kit/schema';
import { defineSlide } from '../types';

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
  title: 'Continuity',
  steps: 1,
  notes: `Continuity at a junction comes in orders: none, position (C0, 0th order), tangent (C1, 1st order), curvature (C2, 2nd order). Left: two circular arcs, as on the lecture's slide; right: two cubic segments.

Press the four buttons to see each case, then break and restore them yourself: drag the start of the second piece away (no continuity), back onto the end of the first (it snaps: C0), turn its tangent into line (C1), then match the curvature (C2). The comb, a tooth per sample as long as the curvature, shows the curvature jump that the eye feels as a "kink in smoothness"; beside each picture the curvature κ(u) itself: at a C1 joint it steps, at a C2 joint it is continuous (for the cubics it may still bend, a kink in the plot).

Ask first (on screen, with a Reveal): the arcs start as C1, same tangent. Is the joint C1 or C2? Most say C2 because it looks smooth; the κ plot steps from +1 to −1.

Ask: the C1 pair looks smooth, so why do car designers insist on C2? (The reflections: a curvature jump shows as a break in the highlight, and a camera moving on a C1 path jerks.)`,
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
