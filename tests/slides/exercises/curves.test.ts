import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bezierSpline, catmullRomSpline, equallySpaced, runge } from '../../../src/math';
import bezierComposite from '../../../src/slides/bezier-composite';
import bezier from '../../../src/slides/bezier';
import catmullRom from '../../../src/slides/catmull-rom';
import hermite from '../../../src/slides/hermite';
import lagrangeSlide from '../../../src/slides/lagrange';
import lagrangeWiggle from '../../../src/slides/lagrange-wiggle';
import {
  bezierG1,
  bezierPeak,
  catmullRomBand,
  hermiteThrough,
  HERMITE_TARGET,
  lagrangeDegree,
  lagrangeLine,
  wiggle,
} from '../../../src/slides/exercises/curves';
import { expectExercise, expectSolutionPasses, stateOf } from './harness';

const RUNS = { numRuns: 60, seed: 20261221 };
const xy = (lo: number, hi: number): fc.Arbitrary<number[]> => fc.tuple(fc.double({ min: lo, max: hi, noNaN: true }), fc.double({ min: lo, max: hi, noNaN: true }));

describe('bezier-g1 (bezier-composite)', () => {
  const spec = bezierComposite.params;
  const p = stateOf(spec).p;
  // default: p3 (−0.6, 0.7), p4 (0, 0), p5 (0.6, −0.7): mirrored legs, C1
  it('passes collinear legs of ratio 2, fails the C1 default and a corner', () => {
    const g1 = p.map((q) => q.slice());
    g1[4] = [1.2, -1.4];
    const corner = p.map((q) => q.slice());
    corner[4] = [0.6, 0.3];
    expectExercise(spec, bezierG1, { p: g1 }, [{}, { p: corner }]);
    expect(bezierG1.check(stateOf(spec)).why).toMatch(/C1/);
  });
  it('solves any state whose joint has a direction', () => {
    fc.assert(
      fc.property(fc.array(xy(-2, 2), { minLength: 7, maxLength: 7 }), (pts) => {
        // a joint in a corner of the panel has no line through it with room on both sides
        fc.pre(Math.max(Math.abs(pts[3]![0]!), Math.abs(pts[3]![1]!)) <= 1.8);
        expectSolutionPasses(spec, bezierG1, stateOf(spec, { p: pts }));
      }),
      RUNS,
    );
  });
});

describe('hermite-through (hermite)', () => {
  const spec = hermite.params;
  it('passes tangents whose difference puts P(½) on the target, fails the default', () => {
    // P(½) = (p1 + p2)/2 + (t1 − t2)/8 with p1 (−1.6, −0.7), p2 (1.6, 0.6): t1 − t2 = 8·((0.5, −0.6) − (0, −0.05))
    expectExercise(spec, hermiteThrough, { t: [[2, -2.2], [-2, 2.2]] }, [{}]);
    expect(hermiteThrough.marks!(stateOf(spec))).toEqual([HERMITE_TARGET]);
  });
  it('solves any pair of end points and tangents', () => {
    fc.assert(
      fc.property(xy(-3, 3), xy(-3, 3), xy(-20, 20), xy(-20, 20), (a, b, s, t) =>
        expectSolutionPasses(spec, hermiteThrough, stateOf(spec, { p: [a, b], t: [s, t] })),
      ),
      RUNS,
    );
  });
});

describe('lagrange-line (lagrange)', () => {
  const spec = lagrangeSlide.params;
  it('passes three collinear points, fails the default parabola and coincident knots', () => {
    expectExercise(spec, lagrangeLine, { pts: [[0.6, 0.4], [2, 1.1], [3.4, 1.8]] }, [{}]);
    expect(lagrangeLine.check(stateOf(spec, { pts: [[1, 0], [1, 1], [2, 2]] })).correct).toBe(false);
  });
  it('solves ordered knots at least 0.1 apart (what the slide keeps)', () => {
    fc.assert(
      fc.property(fc.double({ min: -2, max: 3.7, noNaN: true }), fc.double({ min: 0.1, max: 1 }), fc.double({ min: 0.1, max: 1 }), fc.array(fc.double({ min: -2, max: 4, noNaN: true }), { minLength: 3, maxLength: 3 }), (u0, g1, g2, xs) => {
        fc.pre(u0 + g1 + g2 <= 4);
        const us = [u0, u0 + g1, u0 + g1 + g2];
        expectSolutionPasses(spec, lagrangeLine, stateOf(spec, { pts: us.map((u, i) => [u, xs[i]!]) }));
      }),
      RUNS,
    );
  });
});

describe('lagrange-degree (lagrange-wiggle)', () => {
  const spec = lagrangeWiggle.params;
  it('the errors it reads are the Runge errors (an independent dense scan at n = 10)', () => {
    const knots = equallySpaced(10);
    // Newton's divided differences, not the barycentric form the check uses
    const c = knots.map(runge);
    for (let j = 1; j < c.length; j++) for (let i = c.length - 1; i >= j; i--) c[i] = (c[i]! - c[i - 1]!) / (knots[i]! - knots[i - j]!);
    const P = (x: number): number => c.reduceRight((acc, ci, i) => acc * (x - knots[i]!) + ci, 0);
    let worst = 0;
    for (let i = 0; i <= 20000; i++) worst = Math.max(worst, Math.abs(P(-1 + i / 10000) - runge(-1 + i / 10000)));
    expect(Math.abs(wiggle(10) - worst)).toBeLessThan(1e-3);
  });
  it('passes n = 10 (error 1.92; n = 2…9 stay below 1.05), fails 8, 12 and the default', () => {
    expectExercise(spec, lagrangeDegree, { degree: 10 }, [{ degree: 8 }, { degree: 12 }, { degree: 2 }]);
    expect(lagrangeDegree.check(stateOf(spec, { degree: 12 })).why).toMatch(/P10/);
  });
});

describe('catmull-rom-band (catmull-rom)', () => {
  const spec = catmullRom.params;
  it('the largest tension within 0.07 of the default polygon is 0.35 (independent: a chord-distance scan)', () => {
    const p = stateOf(spec).p;
    const stray = (s: number): number => {
      const c = catmullRomSpline(p, { tension: s });
      let worst = 0;
      for (let i = 0; i <= 5000; i++) {
        const q = c.at(i / 5000);
        let near = Infinity;
        for (let k = 0; k < p.length - 1; k++) {
          const [a, b] = [p[k]!, p[k + 1]!];
          const t = Math.max(0, Math.min(1, ((q[0]! - a[0]!) * (b[0]! - a[0]!) + (q[1]! - a[1]!) * (b[1]! - a[1]!)) / ((b[0]! - a[0]!) ** 2 + (b[1]! - a[1]!) ** 2)));
          near = Math.min(near, Math.hypot(q[0]! - a[0]! - t * (b[0]! - a[0]!), q[1]! - a[1]! - t * (b[1]! - a[1]!)));
        }
        worst = Math.max(worst, near);
      }
      return worst;
    };
    expect(stray(0.35)).toBeLessThan(0.07);
    expect(stray(0.4)).toBeGreaterThan(0.07);
    expectExercise(spec, catmullRomBand, { s: 0.35 }, [{}, { s: 0.3 }, { s: 1 }]);
  });
  it('solves any points (s = 0 always stays on the polygon)', () => {
    fc.assert(
      fc.property(fc.array(xy(-2.2, 2.2), { minLength: 6, maxLength: 6 }), (p) => expectSolutionPasses(spec, catmullRomBand, stateOf(spec, { p }))),
      { ...RUNS, numRuns: 15 },
    );
  });
});

describe('bezier-peak (bezier)', () => {
  const spec = bezier.params;
  it('passes u = 0.53 near the top (u ≈ 0.526), fails u = 0.3 and u = 0.8', () => {
    const c = bezierSpline(stateOf(spec).p);
    expect(c.at(0.53)[1]!).toBeGreaterThan(c.at(0.52)[1]! - 1e-3);
    expectExercise(spec, bezierPeak, { u: 0.53 }, [{ u: 0.3 }, { u: 0.8 }]);
  });
  it('solves any control points', () => {
    fc.assert(
      fc.property(fc.array(xy(-2, 2), { minLength: 4, maxLength: 4 }), (p) => expectSolutionPasses(spec, bezierPeak, stateOf(spec, { p }))),
      RUNS,
    );
  });
});
