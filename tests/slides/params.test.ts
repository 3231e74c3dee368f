import { describe, expect, expectTypeOf, it } from 'vitest';
import { isDeepStrictEqual } from 'node:util';
import fc from 'fast-check';
import {
  bool,
  choice,
  clampParams,
  defaults,
  int,
  num,
  paramsEqual,
  parseParams,
  points,
  safeDecode,
  serializeParams,
} from '../../src/slides/params';
import type { ParamField, ParamSpec, ParamValues } from '../../src/slides/params';

const SEED = { seed: 20261214, numRuns: 10000 } as const;
const PROPERTY_TIMEOUT_MS = 120_000;

/** Every kind, with the awkward cases: an off-grid range, options needing escapes, 1-D, 3-D, empty lists. */
const spec = {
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
type Spec = typeof spec;
type Values = ParamValues<Spec>;

const D = defaults(spec);

/** The ways v fails to be a valid value object of the spec (exact keys, types, ranges, grids, lengths). */
function problems(s: ParamSpec, v: unknown): string[] {
  if (typeof v !== 'object' || v === null) return ['not an object'];
  const out: string[] = [];
  if (Object.getPrototypeOf(v) !== Object.prototype) out.push('prototype');
  if (!isDeepStrictEqual(Object.keys(v), Object.keys(s))) out.push(`keys ${Object.keys(v).join()}`);
  const rec = v as Record<string, unknown>;
  const onGrid = (x: number, base: number, step: number): boolean => {
    const k = (x - base) / step;
    return Math.abs(k - Math.round(k)) < 1e-6;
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
function expectValid(s: ParamSpec, v: unknown): void {
  const p = problems(s, v);
  if (p.length > 0) expect(p).toEqual([]);
}

/** Arbitrary raw values inside each field's range (not yet quantised), often the default. */
function arbField(f: ParamField): fc.Arbitrary<unknown> {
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

function arbValues<S extends ParamSpec>(s: S): fc.Arbitrary<ParamValues<S>> {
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
const queryLike = fc.array(queryFragment, { maxLength: 40 }).map((xs) => xs.join(''));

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

describe('defaults', () => {
  it('is a fresh deep copy on each call', () => {
    const a = defaults(spec);
    const b = defaults(spec);
    expect(a).toEqual(b);
    expect(a.pts).not.toBe(b.pts);
    expect(a.pts[0]).not.toBe(b.pts[0]);
    a.pts[0]![0] = 0.5;
    expect(defaults(spec).pts[0]).toEqual([0, 0]);
    expect(spec.pts.default[0]).toEqual([0, 0]);
  });
});

describe('parseParams: examples', () => {
  const parse = (q: string): Values => parseParams(spec, q);

  it('reads every kind', () => {
    expect(
      parse('n=5&show=0&pts=0.1,0.2;0.3,-0.4&ease=parabolic&k1=0.35&tension=-1.25&pose=1,2,3;4,5,6&keys='),
    ).toEqual({
      ...D,
      n: 5,
      show: false,
      ease: 'parabolic',
      k1: 0.35,
      tension: -1.25,
      pts: [
        [0.1, 0.2],
        [0.3, -0.4],
      ],
      pose: [
        [1, 2, 3],
        [4, 5, 6],
      ],
      keys: [],
    });
    expect(parse('?n=5')).toEqual({ ...D, n: 5 });
    expect(parse('show=true')).toEqual({ ...D, show: true });
    expect(parse('show=false')).toEqual({ ...D, show: false });
  });

  it('returns defaults for empty input', () => {
    expect(parse('')).toEqual(D);
    expect(parse('?')).toEqual(D);
    expect(parse('&&&')).toEqual(D);
  });

  it('quantises and clamps', () => {
    expect(parse('n=99').n).toBe(12);
    expect(parse('n=-99').n).toBe(2);
    expect(parse('n=4.6').n).toBe(5);
    expect(parse('k1=0.123').k1).toBe(0.12);
    expect(parse('k1=0.30000000000000004').k1).toBe(0.3);
    expect(parse('k1=0.07').k1).toBe(0.07); // 7 × 0.01 = 0.07000000000000001 without denoising
    expect(parse('k1=5').k1).toBe(1);
    expect(parse('tension=0.123456').tension).toBe(0.1235);
    expect(parse('tension=-0.00001').tension).toBe(0);
    expect(Object.is(parse('tension=-0.00001').tension, 0)).toBe(true);
    expect(Object.is(parse('n=-0').n, -0)).toBe(false);
    expect(parse('tension=1e-7').tension).toBe(0);
    expect(parse('tension=1e+21').tension).toBe(2);
    expect(parse('odd=100').odd).toBe(7.76667); // the last grid point below max
    expect(parse('odd=0.3').odd).toBe(0.3); // the default is valid though off the grid
    expect(parse('odd=0.31').odd).toBe(0.26667);
    expect(parse('odd=-100').odd).toBe(-0.33333);
    expect(parse('odd=1').odd).toBe(0.86667); // -0.33333 + 4 × 0.3
    expect(parse('pts=2,-2;0.123456,0').pts).toEqual([
      [1, -1],
      [0.1235, 0],
    ]);
  });

  it('falls back field by field on each hostile value', () => {
    const hostile: readonly [string, string][] = [
      ['bad percent-escape', 'n=%E0%A4%A&k1=0.5'],
      ['lone surrogate escape', 'n=%ED%A0%80&k1=0.5'],
      ['bare percent', 'n=%&k1=0.5'],
      ['1e309', 'n=1e309&k1=0.5'],
      ['-1e309', 'n=-1e309&k1=0.5'],
      ['NaN', 'n=NaN&k1=0.5'],
      ['Infinity', 'n=Infinity&k1=0.5'],
      ['-Infinity', 'n=-Infinity&k1=0.5'],
      ['empty value', 'n=&k1=0.5'],
      ['no value', 'n&k1=0.5'],
      ['hex', 'n=0x10&k1=0.5'],
      ['blank', 'n=%201&k1=0.5'],
      ['trailing junk', 'n=5px&k1=0.5'],
      ['unicode digits', 'n=５&k1=0.5'],
      ['unicode junk', 'n=\u{1F600}\u0301\uFFFF&k1=0.5'],
    ];
    for (const [what, q] of hostile) expect(parse(q), what).toEqual({ ...D, k1: 0.5 });
  });

  it('rejects bad bool and enum values', () => {
    for (const v of ['', '2', 'yes', 'TRUE', 'on', '%E0%A4%A']) expect(parse(`show=${v}`).show, v).toBe(true);
    for (const v of ['', 'Sine', 'sine ', 'cubic', 'constructor', 'toString', '%E0%A4%A'])
      expect(parse(`ease=${v}`).ease, v).toBe('sine');
    expect(parse('ease=a%26b%3Dc%3Bd').ease).toBe('a&b=c;d');
    expect(parse('ease=%C3%A7%C3%A9%20%C3%BC').ease).toBe('çé ü');
    expect(parse('ease=__proto__').ease).toBe('__proto__');
  });

  it('gives a points field its default, never a partial list, when anything is wrong', () => {
    const bad = [
      '', // 0 points, minLength 2
      '0,0', // 1 point
      Array.from({ length: 13 }, () => '0,0').join(';'), // 13 points, maxLength 12
      '0,0;1', // wrong dimension
      '0,0;1,1,1',
      '0,0;1,x',
      '0,0;1,',
      '0,0;,1',
      '0,0;1,1;',
      '0,0;1,NaN',
      '0,0;1,1e309',
      '0,0;1,Infinity',
      '0,0;%E0%A4%A',
      'garbage',
    ];
    for (const v of bad) expect(parse(`pts=${v}`).pts, v).toEqual(D.pts);
    expect(parse('keys=').keys).toEqual([]); // minLength 0: empty value is the empty list
    expect(parse('pose=1,2;3,4').pose).toEqual(D.pose);
  });

  it('ignores unknown and prototype keys without polluting anything', () => {
    const q =
      '__proto__=1&constructor=2&prototype=3&toString=4&hasOwnProperty=5&__proto__%5Bx%5D=6&unknown=7&N=8&n=6';
    const v = parse(q);
    expect(v).toEqual({ ...D, n: 6 });
    expect(Object.getPrototypeOf(v)).toBe(Object.prototype);
    expect(Object.keys(v)).toEqual(Object.keys(spec));
    expect(({} as Record<string, unknown>)['x']).toBeUndefined();
    expect(typeof v.toString).toBe('function');
  });

  it('decodes keys and values', () => {
    expect(parse('%6E=7').n).toBe(7);
    expect(parse('pts=0.1%2C0.2%3B0.3%2C0.4').pts).toEqual([
      [0.1, 0.2],
      [0.3, 0.4],
    ]);
    expect(parse('tension=1e%2B0').tension).toBe(1);
  });

  it('takes the last valid occurrence of a duplicate key', () => {
    expect(parse('n=5&n=7').n).toBe(7);
    expect(parse('n=5&n=oops').n).toBe(5);
    expect(parse('n=5&n=').n).toBe(5);
    expect(parse('n=oops&n=6').n).toBe(6);
    expect(parse('pts=0,0;1,1;0.5,0.5&pts=0,0').pts).toHaveLength(3);
  });

  it('returns all defaults for a query over 8192 characters without scanning it', () => {
    const ok = `n=5&tension=${'0'.repeat(8192 - 'n=5&tension=1'.length)}1`;
    expect(ok).toHaveLength(8192);
    expect(parse(ok)).toEqual({ ...D, n: 5, tension: 1 });
    expect(parse(`${ok}0`)).toEqual(D);
    const huge = `n=5&${'x'.repeat(10 * 1024 * 1024)}`;
    const t0 = performance.now();
    expect(parse(huge)).toEqual(D);
    expect(performance.now() - t0).toBeLessThan(1000); // generous: the real cost is ~0
  });
});

describe('serializeParams', () => {
  it('writes only non-default fields, in spec order, compactly', () => {
    expect(serializeParams(spec, D)).toBe('');
    expect(serializeParams(spec, defaults(spec))).toBe('');
    const v: Values = {
      ...D,
      keys: [],
      pts: [
        [0.1, 0.2],
        [0.3, -0.4],
      ],
      show: false,
      n: 5,
      ease: 'a&b=c;d',
      k1: 0.1 + 0.2,
    };
    expect(serializeParams(spec, v)).toBe('n=5&ease=a%26b%3Dc%3Bd&show=0&k1=0.3&pts=0.1,0.2;0.3,-0.4&keys=');
    expect(serializeParams(spec, { ...D, show: true, ease: 'çé ü' })).toBe('ease=%C3%A7%C3%A9%20%C3%BC');
  });

  it('normalises values before writing them', () => {
    expect(serializeParams(spec, { ...D, n: 99, tension: 0.50001, k1: 0.2000001 })).toBe('n=12');
    expect(serializeParams(spec, { ...D, tension: Number.NaN })).toBe('');
  });
});

describe('clampParams: examples', () => {
  it('accepts a valid payload and copies it', () => {
    const payload = {
      ...D,
      n: 7,
      pts: [
        [0.25, -0.5],
        [1, 1],
      ],
    };
    const v = clampParams(spec, payload);
    expect(v).toEqual(payload);
    expect(v.pts).not.toBe(payload.pts);
    expect(v.pts[0]).not.toBe(payload.pts[0]);
  });

  it('falls back field by field', () => {
    const payload = {
      n: '5', // strings are not numbers here
      ease: 'parabolic',
      show: 1,
      k1: Number.NaN,
      tension: Number.POSITIVE_INFINITY,
      odd: Number.POSITIVE_INFINITY, // what 1e309 parses to
      pts: [[0, 0], [1]], // wrong dimension
      pose: [
        [1, 2, 3],
        [1, 2, 3],
        [1, 2, 3],
        [1, 2, 3],
        [1, 2, 3],
      ], // too long
      keys: [[2], [-0.00001]],
    };
    expect(clampParams(spec, payload)).toEqual({ ...D, ease: 'parabolic', keys: [[1], [0]] });
  });

  it('never returns -0', () => {
    const v = clampParams(spec, {
      pts: [
        [-0, 0],
        [1, 1],
      ],
      tension: -0,
      pose: [[-0, -0, -0]],
    });
    expect(Object.is(v.pts[0]![0], -0)).toBe(false);
    expect(Object.is(v.tension, -0)).toBe(false);
    expect(Object.is(v.pose[0]![0], -0)).toBe(false);
    expect(Object.is(defaults({ x: num(-0, -1, 1) }).x, -0)).toBe(false);
  });

  it('returns defaults for non-objects and reads own properties only', () => {
    for (const x of [null, undefined, 0, 'n=5', true, Symbol('s'), [1, 2], () => 1])
      expect(clampParams(spec, x)).toEqual(D);
    const inherited = Object.create({ n: 5 }) as object;
    expect(clampParams(spec, inherited)).toEqual(D);
    const proto = JSON.parse('{"__proto__": {"n": 5}, "constructor": 3, "k1": 0.5}') as unknown;
    const v = clampParams(spec, proto);
    expect(v).toEqual({ ...D, k1: 0.5 });
    expect(Object.getPrototypeOf(v)).toBe(Object.prototype);
    expect(({} as Record<string, unknown>)['n']).toBeUndefined();
  });

  it('survives throwing getters and revoked proxies', () => {
    const getter = Object.defineProperty({ k1: 0.5 }, 'n', {
      enumerable: true,
      get() {
        throw new Error('boom');
      },
    });
    expect(clampParams(spec, getter)).toEqual({ ...D, k1: 0.5 });
    const { proxy, revoke } = Proxy.revocable({}, {});
    revoke();
    expect(clampParams(spec, proxy)).toEqual(D);
    const hostileArray = new Proxy(
      [
        [0, 0],
        [1, 1],
      ],
      {
        get(t, p, r) {
          if (p === '1') throw new Error('boom');
          return Reflect.get(t, p, r) as unknown;
        },
      },
    );
    expect(clampParams(spec, { pts: hostileArray, n: 3 })).toEqual({ ...D, n: 3 });
  });
});

describe('paramsEqual', () => {
  it('compares field by field, points deeply', () => {
    expect(paramsEqual(spec, D, defaults(spec))).toBe(true);
    expect(paramsEqual(spec, D, { ...D, n: 5 })).toBe(false);
    expect(
      paramsEqual(spec, D, {
        ...D,
        pts: [
          [0, 0],
          [1, 0.9999],
        ],
      }),
    ).toBe(false);
    expect(paramsEqual(spec, D, { ...D, pts: [[0, 0]] })).toBe(false);
    expect(
      paramsEqual(spec, D, {
        ...D,
        pts: [
          [0, 0],
          [1, 1],
        ],
      }),
    ).toBe(true);
  });
});

describe('safeDecode', () => {
  it('decodes or returns null', () => {
    expect(safeDecode('a%20b%C3%A9')).toBe('a bé');
    expect(safeDecode('%E0%A4%A')).toBeNull();
    expect(safeDecode('%')).toBeNull();
    expect(safeDecode('%ED%A0%80')).toBeNull();
    expect(safeDecode('')).toBe('');
    expect(safeDecode('a+b')).toBe('a+b');
  });
});

describe('properties (seeded)', () => {
  it(
    'parseParams never throws and stays in range on arbitrary strings',
    () => {
      fc.assert(
        fc.property(
          fc.oneof(
            fc.string({ unit: 'binary', maxLength: 200 }),
            fc.string({ unit: 'grapheme', maxLength: 50 }),
            queryLike,
          ),
          (q) => {
            expectValid(spec, parseParams(spec, q));
          },
        ),
        SEED,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'parseParams(serializeParams(v)) deep-equals v for valid v',
    () => {
      fc.assert(
        fc.property(arbValues(spec), (v) => {
          expectValid(spec, v);
          const again = clampParams(spec, v);
          if (!isDeepStrictEqual(again, v)) expect(again).toEqual(v); // quantisation is idempotent
          const q = serializeParams(spec, v);
          const back = parseParams(spec, q);
          if (!isDeepStrictEqual(back, v)) expect({ q, back }).toEqual({ q, back: v });
          // short numbers: no floating noise such as 0.07000000000000001 in the permalink
          const longNumbers = q.split(/[&=,;]/).filter((t) => /^-?[\d.]+$/.test(t) && t.length > 8);
          if (longNumbers.length > 0) expect(longNumbers).toEqual([]);
          return paramsEqual(spec, back, v) && (q === '') === paramsEqual(spec, v, D);
        }),
        SEED,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );

  it(
    'clampParams never throws and stays in range on anything',
    () => {
      const raw = fc.record(
        Object.fromEntries(Object.entries(spec).map(([k, f]) => [k, fc.oneof(arbField(f), fc.anything())])),
        {
          requiredKeys: [],
        },
      );
      fc.assert(
        fc.property(
          fc.oneof(
            fc.anything({ withNullPrototype: true, withObjectString: true, withSparseArray: true }),
            raw,
          ),
          (x) => {
            expectValid(spec, clampParams(spec, x));
          },
        ),
        SEED,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );
});
