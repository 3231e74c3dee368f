import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { isDeepStrictEqual } from 'node:util';
import { num, points } from '../../../src/slides/kit/schema';
import { applyPatch, clampParams, defaults, paramsEqual } from '../../../src/deck/state/values';
import { arbField, D, expectValid, PROPERTY_TIMEOUT_MS, SEED, spec, type Values } from '../params-fixture';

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

describe('applyPatch (a trusted local change)', () => {
  it('quantises the patched fields and keeps every other value, the same arrays', () => {
    const next = applyPatch(spec, D, { k1: 0.123456, n: 7.4 });
    expect(next.k1).toBe(0.12);
    expect(next.n).toBe(7);
    expect(next.pts).toBe(D.pts);
    expect(next.pose).toBe(D.pose);
  });

  it('keeps the arrays of points already on the grid, so only a moved point is new', () => {
    const start = applyPatch(spec, D, {
      pts: [
        [0.1, 0.2],
        [0.3, 0.4],
        [0.5, 0.6],
      ],
    });
    const moved = start.pts.map((p, i) => (i === 1 ? [0.31234567, 0.4] : p));
    const next = applyPatch(spec, start, { pts: moved });
    expect(next.pts[0]).toBe(start.pts[0]);
    expect(next.pts[2]).toBe(start.pts[2]);
    expect(next.pts[1]).toEqual([0.3123, 0.4]);
  });

  it('drops a NaN, an unknown key and a list of the wrong shape instead of storing them', () => {
    const next = applyPatch(spec, D, {
      k1: Number.NaN,
      pts: [[0, 0, 0]],
      pose: [[1, Number.POSITIVE_INFINITY, 0]],
    } as Partial<Values>);
    expect(next).toEqual(D);
    expect(applyPatch(spec, D, { nope: 1 } as unknown as Partial<Values>)).toEqual(D);
  });

  it('keeps atLeast pairs in order: the field moved pushes the other', () => {
    const s = { t1: num(0.3, 0, 1, 0.01), t2: num(0.7, 0, 1, 0.01, 't2', { atLeast: 't1' }) };
    const d = defaults(s);
    expect(applyPatch(s, d, { t1: 0.9 })).toEqual({ t1: 0.9, t2: 0.9 });
    expect(applyPatch(s, d, { t2: 0.1 })).toEqual({ t1: 0.1, t2: 0.1 });
    expect(clampParams(s, { t1: 0.9, t2: 0.2 })).toEqual({ t1: 0.2, t2: 0.2 });
    const p = { q: points([[0, 0]], { min: -1, max: 1 }) };
    expect(applyPatch(p, defaults(p), { q: [[-0, 0.5]] }).q[0]![0]).toBe(0);
    expect(Object.is(applyPatch(p, defaults(p), { q: [[-0, 0.5]] }).q[0]![0], -0)).toBe(false);
  });
});

describe('properties (seeded)', () => {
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
  it('applyPatch of valid values equals clampParams of them', () => {
    fc.assert(
      fc.property(
        fc.record(Object.fromEntries(Object.entries(spec).map(([k, f]) => [k, arbField(f)])), {
          requiredKeys: [],
        }),
        (raw) => {
          const viaPatch = applyPatch(spec, D, raw as Partial<Values>);
          const viaClamp = clampParams(spec, { ...D, ...raw });
          expectValid(spec, viaPatch);
          if (!isDeepStrictEqual(viaPatch, viaClamp)) expect(viaPatch).toEqual(viaClamp);
          return paramsEqual(spec, viaPatch, viaClamp);
        },
      ),
      SEED,
    );
  });
});
