import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import {
  BEZIER_TO_HERMITE,
  bezierSegments,
  bezierSpline,
  catmullRomSpline,
  hermiteSpline,
  HERMITE_TO_BEZIER,
  multiply4,
  svgPathData,
  threeBezierCode,
  threeCatmullRomCode,
  type PiecewiseCubic,
} from '../../../src/math';
import { IDENTITY } from '../tolerances';

const pts = [
  [-1.9, -0.5],
  [-1.2, 0.6],
  [-0.4, -0.3],
  [0.4, 0.7],
  [1.2, -0.4],
];
const CURVES: [string, PiecewiseCubic][] = [
  ['Catmull-Rom s = 0.5', catmullRomSpline(pts, { tension: 0.5 })],
  ['Catmull-Rom s = 0.2', catmullRomSpline(pts, { tension: 0.2 })],
  [
    'Hermite',
    hermiteSpline(
      [
        [-1.6, -0.7],
        [1.6, 0.6],
      ],
      [
        [1.5, 3.6],
        [2.1, -2.7],
      ],
    ),
  ],
  [
    'Bézier',
    bezierSpline([
      [-1.8, -0.6],
      [-1.5, 0.5],
      [-0.6, 0.7],
      [0, 0],
      [0.6, -0.7],
      [1.3, -0.6],
      [1.8, 0.5],
    ]),
  ],
];

/** The code an author pastes, run against the real three.js. */
function run<T>(code: string): T {
  return new Function('THREE', `${code}\nreturn curve;`)(THREE) as T;
}

describe('HERMITE_TO_BEZIER', () => {
  it('inverts the lecture’s BEZIER_TO_HERMITE', () => {
    const m = multiply4(HERMITE_TO_BEZIER, BEZIER_TO_HERMITE);
    m.forEach((row, i) =>
      row.forEach((x, j) => expect(Math.abs(x - (i === j ? 1 : 0))).toBeLessThan(IDENTITY)),
    );
  });
});

describe('bezierSegments and threeBezierCode', () => {
  for (const [name, curve] of CURVES) {
    it(`${name}: three.js CubicBezierCurve3 from the exported code matches the curve at 101 u per segment`, () => {
      const path = run<THREE.CurvePath<THREE.Vector3>>(threeBezierCode(curve, 12));
      expect(path.curves.length).toBe(curve.segments);
      let worst = 0;
      path.curves.forEach((seg, i) => {
        for (let k = 0; k <= 100; k++) {
          const v = k / 100;
          const p = seg.getPoint(v);
          const q = curve.at((i + v) / curve.segments);
          worst = Math.max(worst, Math.hypot(p.x - q[0]!, p.y - q[1]!, p.z));
        }
      });
      expect(worst).toBeLessThan(1e-11);
    });
  }
  it('a Bézier spline’s segments are its own control points', () => {
    const c = CURVES[3]![1];
    const segs = bezierSegments(c);
    expect(segs[1]![1]![0]).toBeCloseTo(0.6, 14);
    expect(segs[1]![3]).toEqual([1.8, 0.5]);
  });
});

describe('threeCatmullRomCode', () => {
  for (const s of [0.5, 0.2, 0.8]) {
    it(`CatmullRomCurve3 with tension ${s} is our Catmull-Rom with s = ${s} at 501 u`, () => {
      const three = run<THREE.CatmullRomCurve3>(threeCatmullRomCode(pts, s, 12));
      const ours = catmullRomSpline(pts, { tension: s });
      let worst = 0;
      for (let k = 0; k <= 500; k++) {
        const p = three.getPoint(k / 500);
        const q = ours.at(k / 500);
        worst = Math.max(worst, Math.hypot(p.x - q[0]!, p.y - q[1]!));
      }
      expect(worst).toBeLessThan(1e-11);
    });
  }
});

describe('svgPathData', () => {
  it('is M then one C per segment, y flipped, short numbers', () => {
    const d = svgPathData(CURVES[3]![1], { digits: 3 });
    expect(d).toBe('M -1.8 0.6 C -1.5 -0.5, -0.6 -0.7, 0 0 C 0.6 0.7, 1.3 0.6, 1.8 -0.5');
    expect(svgPathData(CURVES[3]![1], { flipY: false, digits: 1 }).startsWith('M -1.8 -0.6')).toBe(true);
    expect(() =>
      svgPathData(
        catmullRomSpline([
          [0, 0, 0],
          [1, 1, 1],
        ]),
      ),
    ).toThrow(/2-D/);
  });
});
