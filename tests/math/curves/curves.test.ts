import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  HERMITE,
  bezierSpline,
  catmullRom,
  catmullRomSpline,
  continuityAt,
  evalCubic,
  hermiteSpline,
  linearSpline,
  sampleCurve,
  sampleInto,
} from '../../../src/math';
import type { Curve, Point } from '../../../src/math';
import { IDENTITY } from '../tolerances';

const pts: Point[] = [
  [0, 0, 0],
  [1, 2, 0.5],
  [3, 1, -1],
  [4, 4, 2],
  [6, 3, 0],
];

function passesThrough(curve: Curve, points: readonly Point[]): void {
  const n = points.length - 1;
  points.forEach((p, i) => expect(curve.at(i / n)).toEqual(p));
  expect(curve.at(0)).toEqual(points[0]);
  expect(curve.at(1)).toEqual(points[n]);
}

describe('composite curves', () => {
  it('linear, hermite and catmull-rom pass exactly through their points (bit for bit)', () => {
    passesThrough(linearSpline(pts), pts);
    passesThrough(catmullRomSpline(pts), pts);
    passesThrough(catmullRomSpline(pts, { tension: 0.3, ends: 'duplicate' }), pts);
    passesThrough(
      hermiteSpline(
        pts,
        pts.map(() => [1, 0, -1]),
      ),
      pts,
    );
    const odd = [[0.1], [0.7], [-0.30000000000000004], [1e-17], [0.2], [0.3], [5]];
    passesThrough(catmullRomSpline(odd), odd);
  });
  it('clamps u outside [0, 1] and NaN', () => {
    const c = catmullRomSpline(pts);
    expect(c.at(-3)).toEqual(pts[0]);
    expect(c.at(1 + 1e-9)).toEqual(pts[4]);
    expect(c.at(NaN)).toEqual(pts[0]);
  });
  it('linear spline is (1 − u) p1 + u p2 per segment with derivative n (p2 − p1)', () => {
    const c = linearSpline([
      [0, 0],
      [2, 4],
      [3, 3],
    ]);
    expect(c.at(0.25)).toEqual([1, 2]);
    expect(c.derivative(0.25)).toEqual([4, 8]);
    expect(c.segmentOf(0.75)).toEqual({ index: 1, localU: 0.5 });
  });
  it('an interior Catmull-Rom segment is Uᵀ M(s) G and the Hermite segment with s(p_{i+1} − p_{i−1})', () => {
    for (const s of [0.5, 0.2, 0.9]) {
      const c = catmullRomSpline(pts, { tension: s });
      const n = pts.length - 1;
      for (let i = 1; i < n - 1; i++) {
        const G = pts.slice(i - 1, i + 3);
        const t0 = pts[i + 1]!.map((x, d) => s * (x - pts[i - 1]![d]!));
        const t1 = pts[i + 2]!.map((x, d) => s * (x - pts[i]![d]!));
        for (const lu of [0.1, 0.5, 0.77]) {
          const p = c.at((i + lu) / n);
          const viaMatrix = evalCubic(catmullRom(s), G, lu);
          const viaHermite = evalCubic(HERMITE, [pts[i]!, pts[i + 1]!, t0, t1], lu);
          p.forEach((x, d) => {
            expect(Math.abs(x - viaMatrix[d]!)).toBeLessThan(IDENTITY);
            expect(Math.abs(x - viaHermite[d]!)).toBeLessThan(IDENTITY);
          });
        }
        expect(c.tangents[i]).toEqual(t0);
      }
    }
  });
  it('extrapolated ends use phantoms 2p1 − p2 and 2pn − p(n−1); explicit ends are used', () => {
    const c = catmullRomSpline([
      [0, 0],
      [1, 0],
      [1, 1],
    ]);
    expect(c.before).toEqual([-1, 0]);
    expect(c.after).toEqual([1, 2]);
    const e = catmullRomSpline(
      [
        [0, 0],
        [1, 0],
      ],
      { ends: { before: [0, -1], after: [1, 1] } },
    );
    expect(e.tangents).toEqual([
      [0.5, 0.5],
      [0.5, 0.5],
    ]);
  });
  it('C1 at every Catmull-Rom joint, C0 only at linear joints, G1 for collinear Bézier controls', () => {
    const c = catmullRomSpline(pts);
    for (let i = 1; i < 4; i++) expect(continuityAt(c, i / 4).k).toBeGreaterThanOrEqual(1);
    const l = linearSpline(pts);
    expect(continuityAt(l, 0.25).k).toBe(0);
    expect(continuityAt(l, 0.25).g1).toBe(false);
    const g1 = bezierSpline([
      [0, 0],
      [1, 1],
      [2, 1],
      [3, 0],
      [5, -2],
      [6, 0],
      [7, 0],
    ]);
    const r = continuityAt(g1, 0.5);
    expect(r.k).toBe(0);
    expect(r.g1).toBe(true);
    expect(Math.abs(r.jumps[0])).toBeLessThan(IDENTITY);
  });
  it('Bézier spline passes through controls[3i], derivative 3n(p2 − p1) at 0', () => {
    const ctrl = [
      [0, 0],
      [0, 1],
      [1, 1],
      [1, 0],
      [2, -1],
      [3, 0],
      [3, 1],
    ];
    const b = bezierSpline(ctrl);
    expect(b.at(0)).toEqual([0, 0]);
    expect(b.at(0.5)).toEqual([1, 0]);
    expect(b.at(1)).toEqual([3, 1]);
    expect(b.derivative(0)).toEqual([0, 6]);
    const g = b.hermiteGeometry(0);
    expect(g[2]).toEqual([0, 3]);
    expect(g[3]).toEqual([0, -3]);
  });
  it('hermite spline honours per-knot and per-segment tangents (local u)', () => {
    const h = hermiteSpline([[0], [1], [3]], [[1], [2], [0]]);
    expect(h.derivative(0)).toEqual([2]);
    expect(h.derivativeSided(0.5, 1, 'left')).toEqual([4]);
    const k = hermiteSpline([[0], [1], [3]], [[1], [2], [5], [0]]);
    expect(continuityAt(k, 0.5).k).toBe(0);
    expect(continuityAt(k, 0.5).g1).toBe(true);
  });
  it('sampleCurve and sampleInto agree, missing dimensions are 0', () => {
    const c = catmullRomSpline([
      [0, 0],
      [1, 2],
      [2, 0],
    ]);
    const buf = sampleInto(c, 10, new Float64Array(33));
    const s = sampleCurve(c, 10);
    s.forEach((p, i) => {
      expect(buf[3 * i]).toBe(p[0]);
      expect(buf[3 * i + 1]).toBe(p[1]);
      expect(buf[3 * i + 2]).toBe(0);
    });
    const high = catmullRomSpline([
      [0, 1, 2, 3],
      [1, 1, 1, 1],
    ]);
    expect(Array.from(sampleInto(high, 1, new Float32Array(6)))).toEqual([0, 1, 2, 1, 1, 1]);
  });
  it('property: random finite input including coincident points never gives NaN', () => {
    const coord = fc.oneof(fc.constant(0), fc.double({ min: -1e3, max: 1e3, noNaN: true }));
    const point = fc.array(coord, { minLength: 2, maxLength: 2 });
    fc.assert(
      fc.property(
        fc.array(point, { minLength: 2, maxLength: 7 }),
        fc.double({ min: -0.5, max: 1.5, noNaN: true }),
        (p, u) => {
          for (const c of [
            catmullRomSpline(p),
            linearSpline(p),
            catmullRomSpline(p, { ends: 'duplicate' }),
          ]) {
            for (const v of [...c.at(u), ...c.derivative(u, 1), ...c.derivative(u, 2)])
              expect(Number.isFinite(v)).toBe(true);
          }
        },
      ),
      { seed: 42, numRuns: 300 },
    );
  });
  it('rejects bad input with messages naming function, argument and rule', () => {
    expect(() => catmullRomSpline([[1, 2]])).toThrow('catmullRomSpline: needs at least 2 points, got 1');
    expect(() =>
      linearSpline([
        [0, 0],
        [1, NaN],
      ]),
    ).toThrow('linearSpline: points[1] is not finite');
    expect(() => linearSpline([[0, 0], [1]])).toThrow('linearSpline: points[1] has dimension 1, expected 2');
    expect(() => bezierSpline([[0], [1], [2], [3], [4]])).toThrow(
      'bezierSpline: needs 3n + 1 controls, got 5',
    );
    expect(() => hermiteSpline([[0], [1], [2]], [[1]])).toThrow(
      'hermiteSpline: needs one tangent per point (3)',
    );
    expect(() => catmullRomSpline([[0], [1]], { ends: { before: [0, 1], after: [1] } })).toThrow(
      'catmullRomSpline: ends.before has dimension 2, expected 1',
    );
    expect(() => catmullRomSpline([[0], [1]], { tension: Infinity })).toThrow(
      'catmullRomSpline: tension must be finite',
    );
    expect(() => sampleCurve(linearSpline([[0], [1]]), 0)).toThrow(
      'sampleCurve: n must be an integer >= 1, got 0',
    );
  });
});
