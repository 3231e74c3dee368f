import { expect } from 'vitest';
import { isDeepStrictEqual } from 'node:util';
import fc from 'fast-check';
import {
  bool,
  choice,
  int,
  num,
  points,
  type ParamField,
  type ParamSpec,
  type ParamValues,
} from '../../src/slides/kit/schema';
import { clampParams, defaults } from '../../src/deck/state/values';
import { ON_GRID } from '../math/tolerances';

/** A spec with every kind and the awkward cases, and seeded arbitraries over it (values and codec tests). */

export const SEED = { seed: 20261214, numRuns: 10000 } as const;
export const PROPERTY_TIMEOUT_MS = 120_000;

/** Every kind, with the awkward cases: an off-grid range, options needing escapes, 1-D, 3-D, empty lists. */
export const spec = {
  n: int(4, 2, 12),
  ease: choice('sine', ['sine', 'parabolic', 'a&b=c;d', 'çé ü', '__proto__'] as const),
  show: bool(true),
  k1: num(0.2, 0, 1, 0.01),
  tension: num(0.5, -2, 2),
  odd: num(0.3, -0.33333, 7.77777, 0.3),
  pts: points(
    [
      [0, 0],
      [1, 1],
    ],
    { min: -1, max: 1, minLength: 2, maxLength: 12 },
  ),
  pose: points([[0, 0, 0]], { min: -10, max: 10, minLength: 0, maxLength: 4 }),
  keys: points([[0.5]], { min: 0, max: 1, maxLength: 5 }),
};
export type Spec = typeof spec;
export type Values = ParamValues<Spec>;

export const D = defaults(spec);

/** The ways v fails to be a valid value object of the spec (exact keys, types, ranges, grids, lengths). */
export function problems(s: ParamSpec, v: unknown): string[] {
  if (typeof v !== 'object' || v === null) return ['not an object'];
  const out: string[] = [];
  if (Object.getPrototypeOf(v) !== Object.prototype) out.push('prototype');
  if (!isDeepStrictEqual(Object.keys(v), Object.keys(s))) out.push(`keys ${Object.keys(v).join()}`);
  const rec = v as Record<string, unknown>;
  const onGrid = (x: number, base: number, step: number): boolean => {
    const k = (x - base) / step;
    return Math.abs(k - Math.round(k)) < ON_GRID;
  };
  const inRange = (x: unknown, min: number, max: number): boolean =>
    typeof x === 'number' && Number.isFinite(x) && !Object.is(x, -0) && x >= min && x <= max;
  for (const [key, f] of Object.entries(s)) {
    const x = rec[key];
    const bad = (why: string) => out.push(`${key}: ${why} (${String(x)})`);
    switch (f.kind) {
      case 'number':
      case 'int':
        if (!inRange(x, f.min, f.max)) bad('out of range');
        else if (f.kind === 'int' && !Number.isInteger(x)) bad('not an integer');
        else if (f.kind === 'number' && x !== f.min && x !== f.max && x !== f.default) {
          if (!(f.step === undefined ? onGrid(x as number, 0, 1e-4) : onGrid(x as number, f.min, f.step)))
            bad('off the grid');
        }
        break;
      case 'bool':
        if (typeof x !== 'boolean') bad('not a boolean');
        break;
      case 'enum':
        if (typeof x !== 'string' || !f.options.includes(x)) bad('not an option');
        break;
      case 'points':
        if (!Array.isArray(x) || x.length < f.minLength || x.length > f.maxLength) bad('bad length');
        else if (
          !x.every(
            (p: unknown) =>
              Array.isArray(p) && p.length === f.dimension && p.every((c) => inRange(c, f.min, f.max)),
          )
        ) {
          bad('bad point');
        }
        break;
    }
  }
  return out;
}

/** Asserts that v is a valid value object of the spec. */
export function expectValid(s: ParamSpec, v: unknown): void {
  const p = problems(s, v);
  if (p.length > 0) expect(p).toEqual([]);
}

/** Arbitrary raw values inside each field's range (not yet quantised), often the default. */
export function arbField(f: ParamField): fc.Arbitrary<unknown> {
  const dbl = (min: number, max: number) => fc.double({ min, max, noNaN: true, noDefaultInfinity: true });
  const raw = ((): fc.Arbitrary<unknown> => {
    switch (f.kind) {
      case 'number':
        return fc.oneof(dbl(f.min, f.max), fc.constantFrom(f.min, f.max));
      case 'int':
        return fc.integer({ min: f.min, max: f.max });
      case 'bool':
        return fc.boolean();
      case 'enum':
        return fc.constantFrom(...f.options);
      case 'points':
        return fc.array(
          fc.array(fc.oneof(dbl(f.min, f.max), fc.constantFrom(f.min, f.max)), {
            minLength: f.dimension,
            maxLength: f.dimension,
          }),
          {
            minLength: f.minLength,
            maxLength: f.maxLength,
          },
        );
    }
  })();
  return fc.oneof({ arbitrary: raw, weight: 4 }, { arbitrary: fc.constant(f.default), weight: 1 });
}

export function arbValues<S extends ParamSpec>(s: S): fc.Arbitrary<ParamValues<S>> {
  const rec: Record<string, fc.Arbitrary<unknown>> = {};
  for (const [k, f] of Object.entries(s)) rec[k] = arbField(f);
  return fc.record(rec).map((raw) => clampParams(s, raw));
}

/** Query-ish text: fragments that hit real keys, separators, bad escapes and number edge cases. */
const queryFragment = fc.oneof(
  fc.constantFrom(
    ...Object.keys(spec),
    '__proto__',
    'constructor',
    'prototype',
    'toString',
    'hasOwnProperty',
  ),
  fc.constantFrom(
    '=',
    '&',
    ';',
    ',',
    '?',
    '%',
    '%2',
    '%E0%A4%A',
    '%ED%A0%80',
    '%26',
    '%3D',
    '%5F%5Fproto%5F%5F',
    '+',
  ),
  fc.constantFrom(
    '1e309',
    '-1e309',
    'NaN',
    'Infinity',
    '-0',
    '0x10',
    ' 1',
    '1.',
    '.5',
    '1e-7',
    '1e+21',
    '0',
    '1',
    'true',
    'sine',
    'parabolic',
  ),
  fc.double().map(String),
  fc.string({ unit: 'binary', maxLength: 8 }),
);
export const queryLike = fc.array(queryFragment, { maxLength: 40 }).map((xs) => xs.join(''));
