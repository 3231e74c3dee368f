import { describe, expect, it } from 'vitest';
import {
  catmullRomSpline,
  lagrangeCurve,
  linearSpline,
  movedBetween,
  movedSamples,
  naturalSpline,
  sampleAtU,
  segmentsMoved,
} from '../../../src/math';
import type { Curve } from '../../../src/math';
import { IDENTITY } from '../tolerances';

const pts = [
  [-2, 0],
  [-1, 0.5],
  [0, -0.3],
  [1, 0.6],
  [2, 0],
  [3, 0.2],
  [4, -0.4],
];
const dragged = pts.map((p, i) => (i === 1 ? [p[0]!, p[1]! + 0.5] : p));

/** Independent reference: the distance at every u = i/(samples − 1), from at() and Math.hypot. */
function distances(a: Curve, b: Curve, samples: number): number[] {
  return Array.from({ length: samples }, (_, i) => {
    const p = a.at(i / (samples - 1));
    const q = b.at(i / (samples - 1));
    return Math.hypot(...p.map((x, d) => x - q[d]!));
  });
}

describe('movedBetween', () => {
  it('reports nothing moved for the same curve', () => {
    const m = movedBetween(catmullRomSpline(pts), catmullRomSpline(pts), 200, 1e-9);
    expect(m.fraction).toBe(0);
    expect(m.max).toBe(0);
  });
  it('moves the whole Lagrange curve but only nearby Catmull-Rom segments', () => {
    const lag = movedBetween(lagrangeCurve(pts), lagrangeCurve(dragged), 601, 1e-6);
    const cr = movedBetween(catmullRomSpline(pts), catmullRomSpline(dragged), 601, 1e-6);
    expect(lag.fraction).toBeGreaterThan(0.95);
    // Catmull-Rom: moving p2 changes the three segments touching it of six (plus rounding at the edges).
    expect(cr.fraction).toBeLessThan(0.5 + 0.01);
    expect(cr.mask[600]).toBe(0);
  });
  it('agrees with distances computed point by point, and fills the mask it is given', () => {
    const [a, b] = [catmullRomSpline(pts), catmullRomSpline(dragged)];
    const ref = distances(a, b, 301);
    const mask = new Uint8Array(301);
    const m = movedBetween(a, b, 301, 0.05, mask);
    expect(m.mask).toBe(mask);
    expect(Array.from(mask)).toEqual(ref.map((d) => (d > 0.05 ? 1 : 0)));
    expect(Math.abs(m.max - Math.max(...ref))).toBeLessThan(IDENTITY); // sqrt of a sum against Math.hypot
    expect(m.fraction).toBe(ref.filter((d) => d > 0.05).length / 301);
  });
});

describe('sampleAtU and movedSamples', () => {
  it('sample a line at exact points, into the buffer they are given', () => {
    const buf = new Float64Array(10);
    const out = sampleAtU(
      linearSpline([
        [0, 0],
        [4, 2],
      ]),
      5,
      buf,
    );
    expect(out).toBe(buf);
    expect([...out]).toEqual([0, 0, 1, 0.5, 2, 1, 3, 1.5, 4, 2]);
    expect(
      sampleAtU(
        linearSpline([
          [0, 0],
          [4, 2],
        ]),
        6,
        buf,
      ),
    ).not.toBe(buf); // too small: a new one
  });
  it('measure a parallel shift exactly: every sample moved by 0.5', () => {
    const a = sampleAtU(
      linearSpline([
        [0, 0],
        [1, 0],
      ]),
      11,
    );
    const b = sampleAtU(
      linearSpline([
        [0, 0.5],
        [1, 0.5],
      ]),
      11,
    );
    const m = movedSamples(a, b, 2, 11, 0.4);
    expect(m.max).toBe(0.5);
    expect(m.fraction).toBe(1);
    expect(movedSamples(a, b, 2, 11, 0.5).fraction).toBe(0); // "more than" the threshold
  });
  it('refuse curves of different dimensions and bad counts', () => {
    expect(() =>
      movedBetween(
        linearSpline([
          [0, 0],
          [1, 0],
        ]),
        linearSpline([
          [0, 0, 0],
          [1, 0, 0],
        ]),
        10,
        0.1,
      ),
    ).toThrow(/same dimension/);
    expect(() => sampleAtU(linearSpline([[0], [1]]), 1)).toThrow(
      'sampleAtU: samples must be an integer >= 2, got 1',
    );
    expect(() => movedSamples(new Float64Array(4), new Float64Array(4), 2, 3, 0.1)).toThrow(
      'movedSamples: before and after need 6 numbers each, got 4 and 4',
    );
    expect(() => movedSamples([0, 0], [0, 0], 1, 2, NaN)).toThrow(
      'movedSamples: threshold must be finite, got NaN',
    );
  });
});

describe('segmentsMoved', () => {
  const six = [
    [-2, -0.5],
    [-1.2, 0.6],
    [-0.3, -0.1],
    [0.5, 0.7],
    [1.3, -0.45],
    [2, 0.35],
  ];
  const up = six.map((p, i) => (i === 3 ? [p[0]!, p[1]! + 0.4] : p));
  const moved = (m: number[]): number[] => m.flatMap((d, i) => (d > 0 ? [i + 1] : []));
  it('dragging p4 moves 2 linear segments, 4 Catmull-Rom segments (exactly 0 elsewhere) and every natural-spline segment', () => {
    expect(moved(segmentsMoved(linearSpline(six), linearSpline(up)))).toEqual([3, 4]);
    const cr = segmentsMoved(catmullRomSpline(six), catmullRomSpline(up));
    expect(moved(cr)).toEqual([2, 3, 4, 5]);
    expect(cr[0]).toBe(0);
    const nat = segmentsMoved(naturalSpline(six), naturalSpline(up));
    expect(moved(nat)).toEqual([1, 2, 3, 4, 5]);
  });
  it('at the dragged point the move is the drag: 0.4 at the end of segment 3', () => {
    expect(segmentsMoved(linearSpline(six), linearSpline(up))[2]).toBeCloseTo(0.4, 12);
  });
  it('rejects curves of different segment counts', () => {
    expect(() => segmentsMoved(linearSpline(six), linearSpline(six.slice(1)))).toThrow(/segmentsMoved/);
  });
});
