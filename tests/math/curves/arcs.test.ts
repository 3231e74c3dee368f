import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { arcLength, bendingEnergy, circularArcs, continuityAt, curvature } from '../../../src/math';
import type { CircularArc, Curve } from '../../../src/math';
import { EVALUATION_ROUNDING, IDENTITY, PRECISE_ARC_LENGTH } from '../tolerances';

/** The continuity slide's pair: arc 1 ends at the origin heading +x with κ = 1, arc 2 starts there. */
const L = 1.1;
const pair = (k2: number, theta = 0, start = [0, 0]): Curve =>
  circularArcs([
    { point: [0, 0], heading: 0, curvature: 1, length: L, anchor: 'end' },
    { point: start, heading: theta, curvature: k2, length: L },
  ]);

/** Centre of an arc from its anchored point and heading: 1/κ to the left of the direction of travel. */
const centre = (a: CircularArc): [number, number] => [
  a.point[0]! - Math.sin(a.heading) / a.curvature,
  a.point[1]! + Math.cos(a.heading) / a.curvature,
];

const H = 1e-5;
/** Bound of the central difference (P(u+h) − P(u−h))/2h: truncation h²/6·max|P‴| plus rounding of P over h. */
const centralBound = (maxThird: number, maxPoint: number): number =>
  (H * H * maxThird) / 6 + (EVALUATION_ROUNDING * maxPoint) / H;

const arc = fc.record({
  point: fc.tuple(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true })),
  heading: fc.double({ min: -4, max: 4, noNaN: true }),
  curvature: fc.oneof(
    fc.double({ min: 0.2, max: 3, noNaN: true }),
    fc.double({ min: -3, max: -0.2, noNaN: true }),
  ),
  length: fc.double({ min: 0.1, max: 2, noNaN: true }),
  anchor: fc.constantFrom('start' as const, 'end' as const),
});

describe('circularArcs', () => {
  it('property: every point lies on its circle, |P(u) − c| = r, and the curvature is 1/r', () => {
    fc.assert(
      fc.property(
        fc.array(arc, { minLength: 1, maxLength: 4 }),
        fc.double({ min: 0, max: 1, noNaN: true }),
        (arcs, u) => {
          const c = circularArcs(arcs);
          const { index } = c.segmentOf(u);
          const a = arcs[index]!;
          const [cx, cy] = centre(a);
          const r = 1 / Math.abs(a.curvature);
          const p = c.at(u);
          expect(Math.abs(Math.hypot(p[0]! - cx, p[1]! - cy) - r)).toBeLessThan(IDENTITY * (r + 10));
          expect(Math.abs(curvature(c, u) * r - 1)).toBeLessThan(IDENTITY);
        },
      ),
      { seed: 20261214, numRuns: 300 },
    );
  });
  it('property: P′ and P″ match central differences of the order below, within the explicit bound', () => {
    fc.assert(
      fc.property(
        fc.array(arc, { minLength: 1, maxLength: 3 }),
        fc.double({ min: 0.02, max: 0.98, noNaN: true }),
        (arcs, v) => {
          const c = circularArcs(arcs);
          const n = arcs.length;
          const { index } = c.segmentOf(v);
          const u = (index + 0.02 + 0.96 * (v * n - Math.floor(v * n))) / n; // inside a segment, away from joints
          const { curvature: k, length } = arcs[c.segmentOf(u).index]!;
          const speed = n * length;
          const maxPoint = 3 + 1 / Math.abs(k) + length + 10;
          for (const order of [1, 2]) {
            const lo = c.derivative(u - H, order - 1);
            const hi = c.derivative(u + H, order - 1);
            const d = c.derivative(u, order);
            // |d^m P/du^m| = speed^m |κ|^(m−1); the (order + 2)-th enters the truncation error
            const third = speed ** (order + 2) * Math.abs(k) ** (order + 1);
            const size = order === 1 ? maxPoint : speed;
            const bound = centralBound(third, size);
            [0, 1].forEach((i) => expect(Math.abs((hi[i]! - lo[i]!) / (2 * H) - d[i]!)).toBeLessThan(bound));
          }
        },
      ),
      { seed: 20261214, numRuns: 200 },
    );
  });
  it('the anchored end is exact, and the slide pair is C1 with a curvature jump (C2 when κ matches)', () => {
    const c = pair(-1);
    expect(c.derivativeSided(0.5, 0, 'left')).toEqual([0, 0]); // arc 1's end, anchored
    expect(c.at(0.5)).toEqual([0, 0]); // arc 2's start
    expect(c.at(1.5)).toEqual(c.at(1));
    const j = continuityAt(c, 0.5);
    expect(j.k).toBe(1);
    expect(Math.abs(j.jumps[2] - (2 * L) ** 2 * 2)).toBeLessThan(IDENTITY); // |κ1 − κ2| (2L)²
    expect(continuityAt(pair(1), 0.5).k).toBe(2);
    expect(continuityAt(pair(1, 0.5), 0.5).k).toBe(0);
    expect(continuityAt(pair(1, 0, [0.3, 0.2]), 0.5).k).toBe(-1);
  });
  it('straight pieces and tiny curvature agree (no cancellation); zero length is a point, never NaN', () => {
    const straight = circularArcs([{ point: [1, 2], heading: 0.3, curvature: 0, length: 2 }]);
    const kappa = 1e-9;
    const bent = circularArcs([{ point: [1, 2], heading: 0.3, curvature: kappa, length: 2 }]);
    for (const u of [0, 0.3, 1]) {
      const p = straight.at(u);
      expect(Math.abs(p[0]! - (1 + 2 * u * Math.cos(0.3)))).toBeLessThan(IDENTITY);
      // the bent arc leaves the line by κ s²/2 at most, s <= 2
      expect(Math.hypot(...bent.at(u).map((x, d) => x - p[d]!))).toBeLessThan((kappa * 2 * 2) / 2 + IDENTITY);
    }
    expect(straight.derivative(0.5, 2)).toEqual([0, 0]);
    const dot = circularArcs([{ point: [1, 1], heading: 2, curvature: 1e6, length: 0 }]);
    expect(dot.at(0.7)).toEqual([1, 1]);
    expect([1, 2, 3].flatMap((o) => dot.derivative(0.7, o))).toEqual([0, 0, 0, 0, 0, 0]);
    expect(curvature(dot, 0.7)).toBe(0);
  });
  it('arc length and bending energy are the closed forms Σ L and Σ (1/n)(nL)⁴κ²', () => {
    const arcs = [
      { point: [0, 0], heading: 0, curvature: 2, length: 0.5 },
      { point: [1, 0], heading: 1, curvature: -0.5, length: 1.5 },
    ];
    const c = circularArcs(arcs);
    expect(Math.abs(arcLength(c) - 2)).toBeLessThan(2 * PRECISE_ARC_LENGTH);
    const energy = arcs.reduce((e, a) => e + ((2 * a.length) ** 4 * a.curvature ** 2) / 2, 0);
    expect(Math.abs(bendingEnergy(c) - energy)).toBeLessThan(IDENTITY * energy);
    expect([c.degree, c.segments, c.dimension]).toEqual([2, 2, 2]);
  });
  it('writes into buffers at an offset and reports segments', () => {
    const c = pair(-1);
    const out = new Float32Array(4);
    c.atInto(0.5, out, 2);
    expect(Array.from(out)).toEqual([0, 0, 0, 0]);
    expect(c.segmentOf(0.75)).toEqual({ index: 1, localU: 0.5 });
    expect(c.segmentOf(1)).toEqual({ index: 1, localU: 1 });
  });
  it('rejects bad input, naming function, argument and rule', () => {
    expect(() => circularArcs([])).toThrow('circularArcs: needs at least 1 arc, got 0');
    expect(() => circularArcs([{ point: [0, 0], heading: 0, curvature: 1, length: -1 }])).toThrow(
      'circularArcs: arcs[0].length must be >= 0, got -1',
    );
    expect(() => circularArcs([{ point: [0], heading: 0, curvature: 1, length: 1 }])).toThrow(
      'circularArcs: arcs[0].point has dimension 1, expected 2',
    );
    expect(() => circularArcs([{ point: [0, 0], heading: NaN, curvature: 1, length: 1 }])).toThrow(
      'circularArcs: arcs[0].heading must be finite, got NaN',
    );
    expect(() => pair(1).derivative(0.5, 1.5)).toThrow('derivative: order must be an integer >= 0, got 1.5');
  });
});
