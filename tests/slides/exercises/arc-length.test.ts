import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { catmullRomSpline } from '../../../src/math';
import problem from '../../../src/slides/arc-length-problem';
import lookup from '../../../src/slides/arc-length-lookup';
import table from '../../../src/slides/arc-length-table';
import { lookupHalf, segmentLength, tableError, tableSamples } from '../../../src/slides/exercises/arc-length';
import { expectExercise, expectSolutionPasses, stateOf } from './harness';

const RUNS = { numRuns: 25, seed: 20261221 };
const keysArb = fc.array(fc.tuple(fc.double({ min: -2, max: 2, noNaN: true }), fc.double({ min: -2, max: 2, noNaN: true })), { minLength: 5, maxLength: 5 });

/** An independent arc length: 20000 chords of the same spline. */
function chords(keys: number[][], a: number, b: number, n = 20000): number {
  const c = catmullRomSpline(keys);
  let s = 0;
  let prev = c.at(a);
  for (let i = 1; i <= n; i++) {
    const q = c.at(a + ((b - a) * i) / n);
    s += Math.hypot(q[0]! - prev[0]!, q[1]! - prev[1]!);
    prev = q;
  }
  return s;
}

describe('segment-length (arc-length-problem)', () => {
  const spec = problem.params;
  const keys = stateOf(spec).keys;
  it('passes the u2 (on the 0.01 grid) where 20000 chords from u1 = 0.2 reach 1.5; fails the default', () => {
    let u2 = 0.2;
    while (chords(keys, 0.2, u2 + 0.01, 2000) < 1.5) u2 += 0.01;
    const pick = [u2, u2 + 0.01].reduce((a, b) => (Math.abs(chords(keys, 0.2, a) - 1.5) < Math.abs(chords(keys, 0.2, b) - 1.5) ? a : b));
    expectExercise(spec, segmentLength, { u1: 0.2, u2: Math.round(pick * 100) / 100 }, [{}, { u1: 0, u2: 1 }]);
  });
  it('solves any keys with a path longer than 1.6', () => {
    fc.assert(
      fc.property(keysArb, (k) => {
        fc.pre(chords(k, 0, 1, 400) > 1.6);
        expectSolutionPasses(spec, segmentLength, stateOf(spec, { keys: k }));
      }),
      { ...RUNS, numRuns: 10 },
    );
  });
});

describe('table-samples (arc-length-table)', () => {
  const spec = table.params;
  const keys = stateOf(spec).keys;
  it('the error it reads is the chord sum against an independent length', () => {
    const L = chords(keys, 0, 1, 200000);
    expect(Math.abs(tableError(keys, 32) - (L - chords(keys, 0, 1, 32)) / L)).toBeLessThan(1e-6);
  });
  it('passes N = 32 (0.099 %), fails N = 25 (0.165 %), 40 (not the fewest) and the default', () => {
    expectExercise(spec, tableSamples, { n: 32 }, [{}, { n: 25 }, { n: 40 }]);
  });
  it('solves any keys', () => {
    fc.assert(fc.property(keysArb, (k) => expectSolutionPasses(spec, tableSamples, stateOf(spec, { keys: k }))), { ...RUNS, numRuns: 10 });
  });
});

describe('lookup-half (arc-length-lookup)', () => {
  const spec = lookup.params;
  const keys = stateOf(spec).keys;
  it('passes the u found by hand from the rows (chords between u = i/N), fails the default 0', () => {
    const n = stateOf(spec).n;
    const c = catmullRomSpline(keys);
    const s = [0];
    for (let i = 1; i <= n; i++) {
      const [a, b] = [c.at((i - 1) / n), c.at(i / n)];
      s.push(s[i - 1]! + Math.hypot(b[0]! - a[0]!, b[1]! - a[1]!));
    }
    const half = s[n]! / 2;
    const i = s.findIndex((x) => x >= half);
    const u = (i - 1 + (half - s[i - 1]!) / (s[i]! - s[i - 1]!)) / n;
    expectExercise(spec, lookupHalf, { ans: Math.round(u * 1000) / 1000 }, [{}, { ans: Math.round(u * 1000) / 1000 + 0.01 }]);
  });
  it('solves any keys and N', () => {
    fc.assert(
      fc.property(keysArb, fc.integer({ min: 2, max: 40 }), (k, n) => expectSolutionPasses(spec, lookupHalf, stateOf(spec, { keys: k, n }))),
      RUNS,
    );
  });
});
