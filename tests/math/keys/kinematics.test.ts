import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { forwardKinematics, forwardKinematicsInto } from '../../../src/math';
import { FLOAT32, IDENTITY } from '../tolerances';

type M3 = number[][];
const mul = (a: M3, b: M3): M3 =>
  a.map((row) => b[0]!.map((_, j) => row.reduce((s, x, k) => s + x * b[k]![j]!, 0)));
const rotation = (t: number): M3 => [
  [Math.cos(t), -Math.sin(t), 0],
  [Math.sin(t), Math.cos(t), 0],
  [0, 0, 1],
];
const translation = (x: number, y: number): M3 => [
  [1, 0, x],
  [0, 1, y],
  [0, 0, 1],
];

/** Independent reference: the chain as a product of homogeneous 2-D transforms T(root) R(θ1) T(l1, 0) R(θ2) … */
function byMatrices(
  root: readonly number[],
  angles: readonly number[],
  bones: readonly number[],
): number[][] {
  let m = translation(root[0]!, root[1]!);
  const out = [[m[0]![2]!, m[1]![2]!]];
  bones.forEach((l, j) => {
    m = mul(mul(m, rotation(angles[j]!)), translation(l, 0));
    out.push([m[0]![2]!, m[1]![2]!]);
  });
  return out;
}

const gap = (a: number[][], b: number[][]): number =>
  Math.max(...a.flatMap((p, k) => p.map((x, d) => Math.abs(x - b[k]![d]!))));

describe('forwardKinematics', () => {
  it('a straight chain reaches the sum of the lengths along its first angle', () => {
    const bones = [0.75, 0.6, 0.32];
    const j = forwardKinematics([0.2, -0.1], [0, 0, 0], bones);
    expect(j[0]).toEqual([0.2, -0.1]);
    expect(Math.abs(j[3]![0]! - (0.2 + 0.75 + 0.6 + 0.32))).toBeLessThan(IDENTITY);
    expect(j[3]![1]).toBe(-0.1);
    const up = forwardKinematics([0, 0], [Math.PI / 3, 0, 0], bones);
    expect(Math.abs(Math.hypot(...up[3]!) - 1.67)).toBeLessThan(IDENTITY);
    expect(Math.abs(Math.atan2(up[3]![1]!, up[3]![0]!) - Math.PI / 3)).toBeLessThan(IDENTITY);
  });
  it('a 90° elbow: the forearm turns left of the upper arm', () => {
    const j = forwardKinematics([0, 0], [0, Math.PI / 2], [2, 1]);
    expect(
      gap(j, [
        [0, 0],
        [2, 0],
        [2, 1],
      ]),
    ).toBeLessThan(IDENTITY);
    const down = forwardKinematics([1, 1], [Math.PI / 2, -Math.PI / 2], [1, 3]);
    expect(
      gap(down, [
        [1, 1],
        [1, 2],
        [4, 2],
      ]),
    ).toBeLessThan(IDENTITY);
  });
  it('property: equals the product of 2-D rotation and translation matrices', () => {
    const angle = fc.double({ min: -2 * Math.PI, max: 2 * Math.PI, noNaN: true });
    const bone = fc.double({ min: 0, max: 3, noNaN: true });
    const chain = fc.array(fc.tuple(angle, bone), { minLength: 0, maxLength: 6 });
    const coord = fc.double({ min: -5, max: 5, noNaN: true });
    fc.assert(
      fc.property(fc.tuple(coord, coord), chain, (root, links) => {
        const angles = links.map(([a]) => a);
        const bones = links.map(([, l]) => l);
        expect(gap(forwardKinematics(root, angles, bones), byMatrices(root, angles, bones))).toBeLessThan(
          IDENTITY * 30,
        );
      }),
      { seed: 20261214, numRuns: 300 },
    );
  });
  it('forwardKinematicsInto writes x, y at a stride and leaves the rest of each vertex alone', () => {
    const out = new Float32Array(12).fill(7);
    forwardKinematicsInto([0, 0], [0, Math.PI / 2, 0], [1, 1, 1], out, 3);
    expect(Array.from(out.filter((_, i) => i % 3 === 2))).toEqual([7, 7, 7, 7]);
    expect(Math.abs(out[9]! - 1)).toBeLessThan(FLOAT32);
    expect(Math.abs(out[10]! - 2)).toBeLessThan(FLOAT32);
  });
  it('rejects bad input, naming function, argument and rule', () => {
    expect(() => forwardKinematics([0, 0], [0], [1, 2])).toThrow(
      'forwardKinematics: needs one angle per bone, got 1 angles for 2 bones',
    );
    expect(() => forwardKinematics([0, 0], [NaN], [1])).toThrow(
      'forwardKinematics: angles[0] must be finite, got NaN',
    );
    expect(() => forwardKinematics([0, 0], [0], [-1])).toThrow(
      'forwardKinematics: bones[0] must be >= 0, got -1',
    );
    expect(() => forwardKinematics([0, 0, 0], [0], [1])).toThrow(
      'forwardKinematics: root has dimension 3, expected 2',
    );
    expect(() => forwardKinematicsInto([0, 0], [0], [1], new Float64Array(3))).toThrow(
      'forwardKinematicsInto: out needs at least 4 numbers, got 3',
    );
  });
});
