import { POSE_RANGE } from '../kit/avars';
import { choice, int, points } from '../kit/schema';
import { defineSlide } from '../types';

export const INTERPS = ['linear', 'catmullRom', 'hermite', 'bezier'] as const;
export const MAX_INB = 12;

export default defineSlide({
  id: 'procedures',
  title: 'Keyframing Procedures',
  notes: `The whole procedure in one place. One: specify the keys; here by forward kinematics, setting each joint angle of the arm. Two: choose the type of interpolation. Three: choose the speed profile. Four: the computer generates the in-betweens, the faint copies.

Pick a key and move its sliders: all in-betweens update at once. Switch linear to Catmull-Rom and watch the hand's path lose its corners at the keys. Switch the speed to ease-in/out and watch the faint copies crowd together at the start and the end.

Ask: with Bézier, why does the arm never reach keys 2 and 3 exactly? (They are control points that pull the curve; it is an approximating curve.) And with Hermite flat tangents, what does the motion do at each key? (It stops.)`,
  params: {
    keys: points(
      [
        [-0.9, -0.5, 100, -20, -10],
        [-0.3, -0.35, 40, 50, 30],
        [0.3, -0.5, 120, 20, 40],
        [0.9, -0.35, 60, -50, -20],
      ],
      { ...POSE_RANGE, minLength: 4, maxLength: 4, label: 'key poses (root x, root y, θ1, θ2, θ3)' },
    ),
    sel: int(1, 0, 3, 'key being edited'),
    interp: choice('catmullRom', INTERPS, 'interpolation'),
    speed: choice('constant', ['constant', 'ease'], 'speed profile'),
    inbetweens: int(4, 0, MAX_INB, 'in-betweens per interval'),
  },
});
