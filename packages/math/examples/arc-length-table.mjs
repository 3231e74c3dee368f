// The lecture's arc-length table: chord sums at u = i/N, and u(s) looked up by linear interpolation.
import { arcLength, arcLengthTable, bezierSpline, uAtArcLength } from 'keyframing-math';

const curve = bezierSpline([
  [0, 0],
  [1, 2],
  [3, 2],
  [4, 0],
]);
const table = arcLengthTable(curve, 10);
for (let i = 0; i <= 10; i += 2) console.log(`u ${table.u[i].toFixed(1)}: s ${table.s[i].toFixed(4)}`);
const half = uAtArcLength(table, table.length / 2);
console.log(`table length ${table.length.toFixed(4)}, precise ${arcLength(curve).toFixed(4)}`);
console.log(`s = L/2 at u ${half.toFixed(4)}`);
