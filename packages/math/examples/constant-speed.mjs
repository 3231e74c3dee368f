// A Catmull-Rom path through five keys, travelled at constant speed: equal times, equal arc lengths.
import { arcLength, catmullRomSpline, constantSpeed, moveAlong } from 'keyframing-math';

const keys = [
  [-1.7, -0.55],
  [-1.25, 0.25],
  [-0.85, 0.45],
  [0.55, -0.5],
  [1.7, 0.55],
];
const path = catmullRomSpline(keys, { tension: 0.5 });
const motion = moveAlong(path, constantSpeed, { method: 'precise' });

const frames = 8;
const u = Array.from({ length: frames + 1 }, (_, i) => motion.uAt(i / frames));
const arcs = u.slice(1).map((b, i) => arcLength(path, u[i], b));
console.log(
  `length ${arcLength(path).toFixed(6)}, ${frames} frames of ${(arcLength(path) / frames).toFixed(6)}`,
);
console.log(`arc per frame from ${Math.min(...arcs).toFixed(6)} to ${Math.max(...arcs).toFixed(6)}`);
console.log(
  `frame 3 at (${motion(3 / frames)
    .map((x) => x.toFixed(4))
    .join(', ')})`,
);
