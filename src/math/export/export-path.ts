import { checkInteger } from '../checks';
import { matrix4, matrixTimesPoints } from '../matrix';
import type { PiecewiseCubic } from '../curves/piecewise';
import type { Matrix4, Point } from '../types';

/**
 * 2-D and 3-D curves out of the deck: as cubic Bézier segments (SVG path data, three.js
 * CubicBezierCurve3), and a Catmull-Rom spline as three.js CatmullRomCurve3.
 */

/**
 * Hermite geometry [P(0), P(1), P′(0), P′(1)] → Bézier controls [p1, p2, p3, p4]: the inverse of the
 * lecture's BEZIER_TO_HERMITE (P′(0) = 3(p2 − p1), P′(1) = 3(p4 − p3)), so p2 = P(0) + P′(0)/3 and
 * p3 = P(1) − P′(1)/3. Every cubic segment of the deck (Hermite, Catmull-Rom via catmullRomToHermite,
 * Bézier) has Hermite geometry, so this converts it exactly.
 */
export const HERMITE_TO_BEZIER: Matrix4 = matrix4([
  [1, 0, 0, 0],
  [1, 0, 1 / 3, 0],
  [0, 1, 0, -1 / 3],
  [0, 1, 0, 0],
]);

/** The curve's segments as Bézier control quadruples, in segment order (exact up to rounding). */
export function bezierSegments(curve: PiecewiseCubic): number[][][] {
  if (curve.degree > 3)
    throw new RangeError(`bezierSegments: needs a curve of degree ≤ 3, got ${curve.degree}`);
  return Array.from({ length: curve.segments }, (_, i) =>
    matrixTimesPoints(HERMITE_TO_BEZIER, curve.hermiteGeometry(i)),
  );
}

const fmt = (x: number, digits: number): string => String(Number(x.toFixed(digits)) + 0);

/**
 * SVG path data `M … C …` of a 2-D curve. `flipY` (default true) negates y: SVG's y axis points down,
 * the lecture's up. Coordinates printed to `digits` decimals (default 6).
 */
export function svgPathData(
  curve: PiecewiseCubic,
  options: { flipY?: boolean; digits?: number } = {},
): string {
  if (curve.dimension !== 2)
    throw new RangeError(`svgPathData: needs a 2-D curve, got dimension ${curve.dimension}`);
  const digits = checkInteger('svgPathData', 'options.digits', options.digits ?? 6, 0);
  const sy = options.flipY === false ? 1 : -1;
  const xy = (p: Point): string => `${fmt(p[0]!, digits)} ${fmt(sy * p[1]!, digits)}`;
  const segs = bezierSegments(curve);
  return [`M ${xy(segs[0]![0]!)}`, ...segs.map((s) => `C ${xy(s[1]!)}, ${xy(s[2]!)}, ${xy(s[3]!)}`)].join(
    ' ',
  );
}

const vec = (p: Point, digits: number): string =>
  `new THREE.Vector3(${[0, 1, 2].map((d) => fmt(p[d] ?? 0, digits)).join(', ')})`;

/**
 * three.js code building the curve as a `THREE.CurvePath` of `CubicBezierCurve3` segments (exact for
 * any cubic spline; 2-D points get z = 0). Segment i is `curve.curves[i]`, its `getPoint(v)` is our
 * P at local v. (CurvePath.getPoint(t) itself walks by arc length, not by u.)
 */
export function threeBezierCode(curve: PiecewiseCubic, digits = 6): string {
  if (curve.dimension > 3)
    throw new RangeError(`threeBezierCode: needs a 2-D or 3-D curve, got dimension ${curve.dimension}`);
  const lines = bezierSegments(curve).map(
    (s) => `curve.add(new THREE.CubicBezierCurve3(${s.map((p) => vec(p, digits)).join(', ')}));`,
  );
  return ['const curve = new THREE.CurvePath();', ...lines].join('\n');
}

/**
 * three.js code for a Catmull-Rom spline through `points` with the lecture's tension s: three.js's
 * 'catmullrom' type uses tangents tension·(p(i+1) − p(i−1)), the lecture's p′ᵢ = s(p(i+1) − p(i−1)),
 * so `tension` is s itself (its default 0.5 is the classic spline; 'centripetal' and 'chordal' are
 * other parameterisations). Open curves extrapolate the ends with 2p1 − p2, as catmullRomSpline's
 * 'extrapolate'; `getPoint(u)` is our P(u) (uniform in segments).
 */
export function threeCatmullRomCode(points: readonly Point[], tension: number, digits = 6): string {
  if (points.length < 2)
    throw new RangeError(`threeCatmullRomCode: needs at least 2 points, got ${points.length}`);
  return [
    'const curve = new THREE.CatmullRomCurve3([',
    ...points.map((p) => `  ${vec(p, digits)},`),
    `], false, 'catmullrom', ${fmt(tension, digits)});`,
  ].join('\n');
}
