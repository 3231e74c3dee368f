import { describe, expect, it } from 'vitest';
import {
  bezierSpline,
  circularArcs,
  curvatureCombInto,
  linearSpline,
  signedCurvature,
  signedCurvatureSamples,
} from '../../../src/math';
import { circle } from '../analytic';
import { EVALUATION_ROUNDING, IDENTITY } from '../tolerances';

const H = 1e-4;

describe('signedCurvature', () => {
  it('is +1/r on a counter-clockwise circle, −1/r clockwise, 0 on a line', () => {
    for (const u of [0, 0.3, 0.77, 1]) {
      expect(Math.abs(signedCurvature(circle([2, 1], 0.5), u) - 2)).toBeLessThan(IDENTITY);
      expect(Math.abs(signedCurvature(circle([2, 1], -4), u) + 0.25)).toBeLessThan(IDENTITY);
      expect(
        signedCurvature(
          linearSpline([
            [0, 0],
            [1, 2],
          ]),
          u,
        ),
      ).toBe(0);
    }
    expect(
      signedCurvature(
        linearSpline([
          [1, 1],
          [1, 1],
        ]),
        0.5,
      ),
    ).toBe(0); // zero speed: 0, not NaN
  });
  it('is 2/(1 + 4u²)^{3/2} on the parabola (u, u²), which turns left', () => {
    const c = bezierSpline([
      [0, 0],
      [1 / 3, 0],
      [2 / 3, 1 / 3],
      [1, 1],
    ]);
    for (const u of [0, 0.25, 0.5, 1])
      expect(Math.abs(signedCurvature(c, u) - 2 / (1 + 4 * u * u) ** 1.5)).toBeLessThan(IDENTITY);
  });
  it('matches the curvature of central differences of P within their explicit error bound', () => {
    const ctl = [
      [0, 0],
      [1, 2],
      [3, -1],
      [4, 1],
    ];
    const c = bezierSpline(ctl);
    // for a cubic the second difference is exact and the first is off by h²/6·P‴, P‴ = 6(p4 − 3p3 + 3p2 − p1)
    const third = Math.hypot(
      ...[0, 1].map((d) => 6 * (ctl[3]![d]! - 3 * ctl[2]![d]! + 3 * ctl[1]![d]! - ctl[0]![d]!)),
    );
    const size = 5; // |P| <= 5 on [0, 1]
    const e1 = (H * H * third) / 6 + (EVALUATION_ROUNDING * size) / H;
    const e2 = (4 * EVALUATION_ROUNDING * size) / (H * H);
    for (let i = 1; i < 20; i++) {
      const u = i / 20;
      const [a, b, m] = [c.at(u - H), c.at(u + H), c.at(u)];
      const v = [0, 1].map((d) => (b[d]! - a[d]!) / (2 * H));
      const w = [0, 1].map((d) => (b[d]! - 2 * m[d]! + a[d]!) / (H * H));
      const speed = Math.hypot(v[0]!, v[1]!);
      const fd = (v[0]! * w[1]! - v[1]! * w[0]!) / speed ** 3;
      const bound =
        (e1 * Math.hypot(w[0]!, w[1]!) + speed * e2) / speed ** 3 +
        (3 * Math.abs(fd) * e1) / speed +
        IDENTITY;
      expect(Math.abs(signedCurvature(c, u) - fd)).toBeLessThan(bound);
    }
  });
  it('takes one-sided limits at a joint and rejects curves that are not 2-D', () => {
    const arcs = circularArcs([
      { point: [0, 0], heading: 0, curvature: 1, length: 1, anchor: 'end' },
      { point: [0, 0], heading: 0, curvature: -2, length: 1 },
    ]);
    expect(Math.abs(signedCurvature(arcs, 0.5, 'left') - 1)).toBeLessThan(IDENTITY);
    expect(Math.abs(signedCurvature(arcs, 0.5) + 2)).toBeLessThan(IDENTITY);
    expect(() =>
      signedCurvature(
        linearSpline([
          [0, 0, 0],
          [1, 1, 1],
        ]),
        0.5,
      ),
    ).toThrow('signedCurvature: curve must be 2-D, got dimension 3');
  });
});

describe('curvatureCombInto', () => {
  it('puts the tips of a circle on the concentric circle of radius r − scale/r', () => {
    const r = 2;
    const out = new Float64Array(10 * 2 * 3);
    expect(curvatureCombInto(circle([1, 1], r), 10, 0.8, out)).toBe(20);
    for (let t = 0; t < 10; t++) {
      const [bx, by, bz, tx, ty, tz] = out.subarray(6 * t, 6 * t + 6);
      expect(Math.abs(Math.hypot(bx! - 1, by! - 1) - r)).toBeLessThan(IDENTITY);
      expect(Math.abs(Math.hypot(tx! - 1, ty! - 1) - (r - 0.8 / r))).toBeLessThan(IDENTITY);
      expect([bz, tz]).toEqual([0, 0]);
    }
    // negative scale: outside the bend
    curvatureCombInto(circle([1, 1], r), 10, -0.8, out);
    expect(Math.abs(Math.hypot(out[3]! - 1, out[4]! - 1) - (r + 0.8 / r))).toBeLessThan(IDENTITY);
  });
  it('a line has no teeth: each tip is its base point', () => {
    const out = new Float32Array(2 * 5 * 2 * 2);
    curvatureCombInto(
      linearSpline([
        [0, 0],
        [1, 1],
        [3, 0],
      ]),
      5,
      1,
      out,
      { stride: 2 },
    );
    for (let k = 0; k < out.length; k += 4) expect([out[k + 2], out[k + 3]]).toEqual([out[k], out[k + 1]]);
  });
  it("'path' goes there and back; a joint gets a tooth for each side (the two arcs' curvatures)", () => {
    const arcs = circularArcs([
      { point: [0, 0], heading: 0, curvature: 1, length: 1, anchor: 'end' },
      { point: [0, 0], heading: 0, curvature: -1, length: 1 },
    ]);
    const out = new Float32Array(2 * 4 * 3 * 3);
    expect(curvatureCombInto(arcs, 4, -0.25, out, { layout: 'path' })).toBe(24);
    const tooth = (k: number): number[] => Array.from(out.subarray(9 * k, 9 * k + 9));
    const endOfFirst = tooth(3);
    const startOfSecond = tooth(4);
    expect(endOfFirst.slice(6)).toEqual(endOfFirst.slice(0, 3));
    // both at the origin heading +x: arc 1 turns left (tooth down, outside), arc 2 turns right (tooth up)
    expect(endOfFirst.slice(3, 5)).toEqual([0, -0.25]);
    expect(startOfSecond.slice(3, 5)).toEqual([0, 0.25]);
  });
  it('rejects bad input, naming function, argument and rule', () => {
    const c = linearSpline([
      [0, 0],
      [1, 1],
    ]);
    expect(() => curvatureCombInto(c, 5, 1, new Float64Array(29))).toThrow(
      'curvatureCombInto: out needs at least 30 numbers, got 29',
    );
    expect(() => curvatureCombInto(c, 1, 1, new Float64Array(30))).toThrow(
      'curvatureCombInto: teeth must be an integer >= 2, got 1',
    );
    expect(() => curvatureCombInto(c, 5, NaN, new Float64Array(30))).toThrow(
      'curvatureCombInto: scale must be finite, got NaN',
    );
    expect(() => curvatureCombInto(c, 5, 1, new Float64Array(30), { layout: 'dots' as never })).toThrow(
      "curvatureCombInto: options.layout must be 'pairs' or 'path', got dots",
    );
  });
});

describe('signedCurvatureSamples', () => {
  it('is 1/r all along a circle, with perSegment + 1 samples from u = 0 to 1', () => {
    const { u, kappa } = signedCurvatureSamples(circle([0, 0], 0.5), 8);
    expect(u.length).toBe(9);
    expect([u[0], u[8]]).toEqual([0, 1]);
    for (const k of kappa) expect(Math.abs(k - 2)).toBeLessThan(IDENTITY);
  });
  it('is 2/(1 + 4u²)^{3/2} along the parabola (u, u²)', () => {
    const c = bezierSpline([
      [0, 0],
      [1 / 3, 0],
      [2 / 3, 1 / 3],
      [1, 1],
    ]);
    const { u, kappa } = signedCurvatureSamples(c, 10);
    u.forEach((x, i) => expect(Math.abs(kappa[i]! - 2 / (1 + 4 * x * x) ** 1.5)).toBeLessThan(IDENTITY));
  });
  it('shows a joint twice, left value then right: two arcs of curvature 1 and −1 step at u = 1/2', () => {
    const c = circularArcs([
      { point: [0, 0], heading: 0, curvature: 1, length: 1, anchor: 'end' },
      { point: [0, 0], heading: 0, curvature: -1, length: 1 },
    ]);
    const { u, kappa } = signedCurvatureSamples(c, 4);
    expect(u.length).toBe(10);
    expect([u[4], u[5]]).toEqual([0.5, 0.5]);
    expect(Math.abs(kappa[4]! - 1)).toBeLessThan(IDENTITY);
    expect(Math.abs(kappa[5]! + 1)).toBeLessThan(IDENTITY);
    expect(() => signedCurvatureSamples(c, 0)).toThrow(RangeError);
  });
});
