import { bench, describe } from 'vitest';
import { CatmullRomCurve3, Vector3 } from 'three';
import { arcLengthTable, catmullRomSpline, constantSpeed, moveAlong } from '../../../src/math';
import { BENCH_POINTS, spacingErrors } from '../spacing';

/**
 * Ours against three.js CatmullRomCurve3 ('catmullrom', tension 0.5, open, 8 points in 3-D; three's
 * phantom end points 2p1 − p2 and 2pn − p(n−1) are our 'extrapolate'). Run: npx vitest bench --run
 */
const DIVISIONS = 200;
const SPACED = 1000;
const vectors = BENCH_POINTS.map((p) => new Vector3(p[0], p[1], p[2]));
const three = new CatmullRomCurve3(vectors, false, 'catmullrom', 0.5);
three.arcLengthDivisions = DIVISIONS;
const ours = catmullRomSpline(BENCH_POINTS, { tension: 0.5 });
const target = new Vector3();
/** three.js's cache flag (missing from @types/three): set it to rebuild the table as a drag would. */
const invalidate = (): void => {
  (three as unknown as { needsUpdate: boolean }).needsUpdate = true;
};
const out = new Float64Array(3);
let sink = 0;

// accuracy, once per run: how far 1000 "equally spaced" points are from equal arc-length spacing
{
  invalidate();
  const threeU = Array.from({ length: SPACED + 1 }, (_, k) => three.getUtoTmapping(k / SPACED, 0));
  const report: Record<string, { spacing: number; position: number }> = {
    three: spacingErrors(ours, threeU),
  };
  for (const method of ['table', 'precise'] as const) {
    const m = moveAlong(ours, constantSpeed, { samples: DIVISIONS, method });
    report[method] = spacingErrors(
      ours,
      Array.from({ length: SPACED + 1 }, (_, k) => m.uAt(k / SPACED)),
    );
  }
  console.log(
    `accuracy, ${SPACED} spaced points, ${DIVISIONS} table intervals (worst relative spacing / position error):`,
  );
  for (const [k, v] of Object.entries(report)) {
    console.log(
      `  ${k.padEnd(8)} spacing ${v.spacing.toExponential(2)}  position ${v.position.toExponential(2)}`,
    );
  }
}

describe('evaluate 1000 points', () => {
  bench('three getPoint (target reused)', () => {
    for (let k = 0; k <= 1000; k++) sink += three.getPoint(k / 1000, target).x;
  });
  bench('ours atInto', () => {
    for (let k = 0; k <= 1000; k++) sink += ours.atInto(k / 1000, out)[0]!;
  });
  bench('ours at (allocating)', () => {
    for (let k = 0; k <= 1000; k++) sink += ours.at(k / 1000)[0]!;
  });
});

describe(`arc-length table, ${DIVISIONS} intervals`, () => {
  bench('three getLengths', () => {
    invalidate();
    sink += three.getLengths(DIVISIONS).length;
  });
  bench('ours arcLengthTable', () => {
    sink += arcLengthTable(ours, DIVISIONS).length;
  });
});

describe(`${SPACED} points at equal arc length (table rebuilt each time, as on a drag)`, () => {
  bench('three getSpacedPoints', () => {
    invalidate();
    sink += three.getSpacedPoints(SPACED).length;
  });
  bench("ours moveAlong method 'table' (incl. building the curve)", () => {
    const m = moveAlong(catmullRomSpline(BENCH_POINTS), constantSpeed, { samples: DIVISIONS });
    for (let k = 0; k <= SPACED; k++) sink += m.atInto(k / SPACED, out)[0]!;
  });
  bench("ours moveAlong method 'precise' (incl. building the curve)", () => {
    const m = moveAlong(catmullRomSpline(BENCH_POINTS), constantSpeed, {
      samples: DIVISIONS,
      method: 'precise',
    });
    for (let k = 0; k <= SPACED; k++) sink += m.atInto(k / SPACED, out)[0]!;
  });
});

export { sink };
