import { describe, expect, expectTypeOf, it } from 'vitest';
import {
  bool,
  checkSpec,
  choice,
  int,
  num,
  points,
  type ParamField,
  type ParamValues,
} from '../../../src/slides/kit/schema';
import { spec, type Values } from '../../deck/params-fixture';

describe('builders', () => {
  it('infer literal value types', () => {
    expectTypeOf<Values['n']>().toEqualTypeOf<number>();
    expectTypeOf<Values['ease']>().toEqualTypeOf<'sine' | 'parabolic' | 'a&b=c;d' | 'çé ü' | '__proto__'>();
    expectTypeOf<Values['show']>().toEqualTypeOf<boolean>();
    expectTypeOf<Values['k1']>().toEqualTypeOf<number>();
    expectTypeOf<Values['pts']>().toEqualTypeOf<number[][]>();
    expectTypeOf<ParamValues<{ e: ParamField & { kind: 'enum' } }>['e']>().toEqualTypeOf<string>();
    // @ts-expect-error the default must be one of the options
    expect(() => choice('cubic', ['sine', 'parabolic'] as const)).toThrow(RangeError);
  });

  it('record the fields exactly', () => {
    expect(num(0.2, 0, 1, 0.01, 'k₁')).toEqual({
      kind: 'number',
      default: 0.2,
      min: 0,
      max: 1,
      step: 0.01,
      label: 'k₁',
    });
    expect(num(0.5, -2, 2)).toEqual({ kind: 'number', default: 0.5, min: -2, max: 2 });
    expect(int(4, 2, 12)).toEqual({ kind: 'int', default: 4, min: 2, max: 12 });
    expect(bool(false, 'show')).toEqual({ kind: 'bool', default: false, label: 'show' });
    expect(choice('b', ['a', 'b'])).toEqual({ kind: 'enum', default: 'b', options: ['a', 'b'] });
    expect(spec.pts).toEqual({
      kind: 'points',
      default: [
        [0, 0],
        [1, 1],
      ],
      dimension: 2,
      minLength: 2,
      maxLength: 12,
      min: -1,
      max: 1,
    });
    expect(spec.keys.minLength).toBe(0);
    expect(spec.keys.maxLength).toBe(5);
    expect(points([[0]], { min: 0, max: 1 }).maxLength).toBe(64);
    expect(points([], { min: 0, max: 1, dimension: 3 }).dimension).toBe(3);
  });

  it('reject a bad spec with a RangeError naming the builder and the rule', () => {
    expect(() => num(2, 0, 1)).toThrow(new RangeError('num: default 2 is outside [0, 1]'));
    expect(() => num(0, 1, 0)).toThrow(/num: needs finite min <= max/);
    expect(() => num(0, 0, 1, 0)).toThrow(/num: step must be finite and > 0/);
    expect(() => int(1.5, 0, 3)).toThrow(/int: default, min and max must be integers/);
    expect(() => choice('x', [] as string[])).toThrow(/choice: needs at least 1 option/);
    expect(() => points([], { min: 0, max: 1 })).toThrow(/points: dimension must be an integer >= 1/);
    expect(() => points([[0, 0]], { min: 0, max: 1, minLength: 2 })).toThrow(/points: default has 1 points/);
    expect(() => points([[0, 0], [0]], { min: 0, max: 1 })).toThrow(
      /points: default point 1 has 1 coordinates/,
    );
    expect(() => points([[0, 2]], { min: 0, max: 1 })).toThrow(/points: default point 0 is outside/);
  });
});

describe('checkSpec', () => {
  it('accepts ordered knots and names the field of a broken rule', () => {
    expect(() =>
      checkSpec('s', { t1: num(0.3, 0, 1), t2: num(0.7, 0, 1, 0.01, 't2', { atLeast: 't1' }) }),
    ).not.toThrow();
    expect(() => checkSpec('s', { t2: num(0.7, 0, 1, 0.01, 't2', { atLeast: 't1' }) })).toThrow(
      /s: field "t2" is atLeast "t1"/,
    );
    expect(() =>
      checkSpec('s', { t1: num(0.8, 0, 1), t2: num(0.7, 0, 1, 0.01, 't2', { atLeast: 't1' }) }),
    ).toThrow(/defaults to 0.7, below "t1"/);
  });
});
