import { checkFinite, checkInteger, checkPoint } from '../checks';
import type { NumericArray, Point } from '../types';

/**
 * Forward kinematics of a planar chain: a root, then bone j of length bones[j] turned by angles[j]
 * (radians) relative to bone j − 1; angles[0] is measured from +x. Each joint turns everything after
 * it, so the absolute direction of bone j is the running sum angles[0] + … + angles[j].
 */

function check(fn: string, root: Point, angles: readonly number[], bones: readonly number[]): void {
  if (valid(root, angles, bones)) return; // the messages below are built only for bad input
  checkPoint(fn, 'root', root, 2);
  if (!Array.isArray(angles)) throw new TypeError(`${fn}: angles must be an array of numbers`);
  if (!Array.isArray(bones)) throw new TypeError(`${fn}: bones must be an array of numbers`);
  if (angles.length !== bones.length) {
    throw new RangeError(
      `${fn}: needs one angle per bone, got ${angles.length} angles for ${bones.length} bones`,
    );
  }
  for (let j = 0; j < bones.length; j++) {
    checkFinite(fn, `angles[${j}]`, angles[j]);
    if (checkFinite(fn, `bones[${j}]`, bones[j]) < 0)
      throw new RangeError(`${fn}: bones[${j}] must be >= 0, got ${bones[j]}`);
  }
}

/** The fast path of check: the same rules, tested without building a message (per-frame drawing). */
function valid(root: Point, angles: readonly number[], bones: readonly number[]): boolean {
  if (!(Array.isArray(root) || ArrayBuffer.isView(root)) || root.length !== 2) return false;
  if (!Array.isArray(angles) || !Array.isArray(bones) || angles.length !== bones.length) return false;
  const x: unknown = root[0];
  const y: unknown = root[1];
  if (typeof x !== 'number' || typeof y !== 'number' || !Number.isFinite(x) || !Number.isFinite(y))
    return false;
  for (let j = 0; j < bones.length; j++) {
    const a: unknown = angles[j];
    const b: unknown = bones[j];
    if (typeof a !== 'number' || !Number.isFinite(a) || typeof b !== 'number' || !Number.isFinite(b) || b < 0)
      return false;
  }
  return true;
}

/**
 * Writes the joint positions [root, joint 1, …, tip] (bones.length + 1 points) into `out`, point k at
 * offset + k·stride (x, y; further numbers of a stride untouched). No allocation, for per-frame drawing.
 */
export function forwardKinematicsInto<T extends NumericArray>(
  root: Point,
  angles: readonly number[],
  bones: readonly number[],
  out: T,
  stride = 2,
  offset = 0,
): T {
  const fn = 'forwardKinematicsInto';
  check(fn, root, angles, bones);
  checkInteger(fn, 'stride', stride, 2);
  checkInteger(fn, 'offset', offset, 0);
  const need = offset + bones.length * stride + 2;
  if (out.length < need) throw new RangeError(`${fn}: out needs at least ${need} numbers, got ${out.length}`);
  let x = root[0]!;
  let y = root[1]!;
  let a = 0;
  out[offset] = x;
  out[offset + 1] = y;
  for (let j = 0; j < bones.length; j++) {
    a += angles[j]!;
    x += bones[j]! * Math.cos(a);
    y += bones[j]! * Math.sin(a);
    out[offset + (j + 1) * stride] = x;
    out[offset + (j + 1) * stride + 1] = y;
  }
  return out;
}

/** The joint positions [root, joint 1, …, tip] as fresh [x, y] arrays. */
export function forwardKinematics(
  root: Point,
  angles: readonly number[],
  bones: readonly number[],
): number[][] {
  check('forwardKinematics', root, angles, bones);
  const flat = forwardKinematicsInto(root, angles, bones, new Array<number>(2 * bones.length + 2));
  return Array.from({ length: bones.length + 1 }, (_, k) => [flat[2 * k]!, flat[2 * k + 1]!]);
}
