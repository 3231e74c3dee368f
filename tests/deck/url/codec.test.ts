import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  askedId,
  embedSnippet,
  formatHash,
  pageBase,
  parseHash,
  slideLink,
} from '../../../src/deck/url/codec';
import { clampParams, defaults, paramsEqual } from '../../../src/deck/state/values';
import { parseParams, safeDecode, serializeParams } from '../../../src/deck/url/codec';
import { isDeepStrictEqual } from 'node:util';
import {
  arbValues,
  D,
  expectValid,
  PROPERTY_TIMEOUT_MS,
  queryLike,
  spec,
  type Values,
} from '../params-fixture';

const SEED = { seed: 20261214, numRuns: 10000 } as const;
const PARAMS_SEED = SEED;
const ID_RE = /^[a-z0-9-]{1,64}$/;

describe('parseHash', () => {
  it('reads ids and queries', () => {
    expect(parseHash('#/title')).toEqual({ id: 'title', query: '' });
    expect(parseHash('#/lagrange-wiggle?n=8')).toEqual({ id: 'lagrange-wiggle', query: 'n=8' });
    expect(parseHash('#/lagrange-wiggle?n=8&pts=0.1,0.2;0.3,-0.4')).toEqual({
      id: 'lagrange-wiggle',
      query: 'n=8&pts=0.1,0.2;0.3,-0.4',
    });
    expect(parseHash('#lagrange')).toEqual({ id: 'lagrange', query: '' }); // missing slash
    expect(parseHash('/lagrange')).toEqual({ id: 'lagrange', query: '' }); // missing '#'
    expect(parseHash('#/title/')).toEqual({ id: 'title', query: '' }); // trailing slash
    expect(parseHash('#/3')).toEqual({ id: '3', query: '' });
  });

  it('keeps the query raw: parseParams decodes it', () => {
    expect(parseHash('#/a?ease=a%26b&x=%E0%A4%A')).toEqual({ id: 'a', query: 'ease=a%26b&x=%E0%A4%A' });
    expect(parseHash('#/a?b?c')).toEqual({ id: 'a', query: 'b?c' });
  });

  it('decodes the id safely', () => {
    expect(parseHash('#/%6Cagrange')).toEqual({ id: 'lagrange', query: '' });
    expect(parseHash('#/%E0%A4%A?n=1')).toEqual({ id: null, query: 'n=1' });
    expect(parseHash('#/%')).toEqual({ id: null, query: '' });
  });

  it('gives a null id for empty input and garbage', () => {
    const nulls = [
      '',
      '#',
      '#/',
      '#/?n=1',
      '#//',
      '#/Title',
      '#/title slide',
      '#/title%20slide',
      '#/a_b',
      '#/a/b',
      '#/../etc',
      '#/<script>',
      '#/__proto__',
      '#/ｔｉｔｌｅ',
      '#/\u{1F600}',
      '#/title\n',
      `#/${'a'.repeat(65)}`,
      `#/${'%61'.repeat(65)}`,
    ];
    for (const h of nulls) expect(parseHash(h).id, h).toBeNull();
    expect(parseHash(`#/${'a'.repeat(64)}`).id).toBe('a'.repeat(64));
    expect(parseHash('#/?n=1').query).toBe('n=1');
  });

  it('copes with a 10 MB hash', () => {
    const big = `#/${'a'.repeat(10 * 1024 * 1024)}`;
    expect(parseHash(big)).toEqual({ id: null, query: '' });
    const bigQuery = parseHash(`#/title?${'x'.repeat(10 * 1024 * 1024)}`);
    expect(bigQuery.id).toBe('title');
    expect(bigQuery.query).toHaveLength(10 * 1024 * 1024);
  });

  it('never throws and yields a valid id or null (seeded property)', () => {
    const junk = fc.constantFrom(
      '#',
      '/',
      '?',
      '%',
      '%E0%A4%A',
      '%2F',
      '&',
      '=',
      'title',
      'a-b',
      'A',
      '\u{1F600}',
    );
    const hashLike = fc
      .array(fc.oneof(junk, fc.string({ unit: 'binary', maxLength: 6 })), { maxLength: 12 })
      .map((xs) => xs.join(''));
    fc.assert(
      fc.property(
        fc.oneof(
          fc.string({ unit: 'binary', maxLength: 100 }),
          fc.string({ unit: 'grapheme', maxLength: 30 }),
          hashLike,
        ),
        (h) => {
          const { id, query } = parseHash(h);
          return (id === null || ID_RE.test(id)) && typeof query === 'string';
        },
      ),
      SEED,
    );
  });

  it('reads back what formatHash writes (seeded property)', () => {
    const id = fc.string({
      unit: fc.constantFrom(...'abcdefghijklmnopqrstuvwxyz0123456789-'),
      minLength: 1,
      maxLength: 64,
    });
    const query = fc.string({ unit: fc.constantFrom(...'abz019=&;,.-%'), maxLength: 40 });
    fc.assert(
      fc.property(id, query, (i, q) => {
        const back = parseHash(formatHash(i, q));
        return back.id === i && back.query === q;
      }),
      SEED,
    );
  });
});

describe('formatHash', () => {
  it('writes #/id or #/id?query', () => {
    expect(formatHash('title', '')).toBe('#/title');
    expect(formatHash('lagrange-wiggle', 'n=8')).toBe('#/lagrange-wiggle?n=8');
    expect(formatHash('lagrange-wiggle', '?n=8')).toBe('#/lagrange-wiggle?n=8');
    expect(formatHash('lagrange-wiggle', '?')).toBe('#/lagrange-wiggle');
  });
});

describe('embedSnippet', () => {
  const tail =
    'width="960" height="540" style="border:0;aspect-ratio:16/9;width:100%;height:auto" loading="lazy" allow="fullscreen"></iframe>';

  it('builds the iframe exactly', () => {
    expect(
      embedSnippet('https://example.org/deck/', 'lagrange-wiggle', 'n=8&pts=0,0;1,1', 'Lagrange wiggle'),
    ).toBe(
      `<iframe src="https://example.org/deck/?embed#/lagrange-wiggle?n=8&amp;pts=0,0;1,1" title="Lagrange wiggle" ${tail}`,
    );
    expect(embedSnippet('https://example.org/deck/index.html', 'title', '', 'Title')).toBe(
      `<iframe src="https://example.org/deck/index.html?embed#/title" title="Title" ${tail}`,
    );
  });

  it('merges with an existing query and drops an existing fragment', () => {
    expect(embedSnippet('https://x.org/?lang=en#/old', 'a', '', 'A')).toBe(
      `<iframe src="https://x.org/?lang=en&amp;embed#/a" title="A" ${tail}`,
    );
    expect(embedSnippet('https://x.org/?', 'a', '', 'A')).toBe(
      `<iframe src="https://x.org/?embed#/a" title="A" ${tail}`,
    );
  });

  it('escapes & < > " \' in attribute values', () => {
    const s = embedSnippet(
      'https://x.org/"><script>alert(1)</script>',
      'a',
      "q='1'&r=<2>",
      `Bézier "curves" & <Hermite>'s`,
    );
    expect(s).toBe(
      '<iframe src="https://x.org/&quot;&gt;&lt;script&gt;alert(1)&lt;/script&gt;?embed#/a?q=&#39;1&#39;&amp;r=&lt;2&gt;"' +
        ` title="Bézier &quot;curves&quot; &amp; &lt;Hermite&gt;&#39;s" ${tail}`,
    );
    expect(s.match(/"/g)).toHaveLength(2 * 7); // seven attributes, no stray quote
  });
});

describe('pageBase and slideLink: the one way to build a link', () => {
  it('drops the mode words and keeps every other word of the query', () => {
    expect(pageBase('https://x.org/course/keyframing/?embed&lang=en#/hermite')).toBe(
      'https://x.org/course/keyframing/?lang=en',
    );
    expect(pageBase('https://x.org/k/?lang=en&embed&report=https%3A%2F%2Fc.org#/a')).toBe(
      'https://x.org/k/?lang=en',
    );
    expect(pageBase('https://x.org/k/?speaker#/a?n=1')).toBe('https://x.org/k/');
    expect(pageBase('https://x.org/k/?print-pdf&notes')).toBe('https://x.org/k/');
    expect(pageBase('file:///media/usb/dist/index.html?embed#/x')).toBe('file:///media/usb/dist/index.html');
    expect(pageBase('https://x.org/k/?EMBED=1&%E0%A4%A=2')).toBe('https://x.org/k/?%E0%A4%A=2');
  });

  it('builds the full-lecture link, the copy link and the embed link of an embed with other words', () => {
    const here = 'https://x.org/course/keyframing/?embed&lang=en#/hermite?component=y';
    expect(slideLink(here, 'hermite', 'component=y')).toBe(
      'https://x.org/course/keyframing/?lang=en#/hermite?component=y',
    );
    expect(slideLink(here, 'hermite', '', 'embed')).toBe(
      'https://x.org/course/keyframing/?lang=en&embed#/hermite',
    );
    expect(slideLink('https://x.org/k/', 'title', '', 'embed')).toBe('https://x.org/k/?embed#/title');
  });
});

describe('askedId', () => {
  it('gives the name a hash asks for, valid or not, decoded and short', () => {
    expect(askedId('#/lagrange-wigle?n=2')).toBe('lagrange-wigle');
    expect(askedId('#/Lagrange')).toBe('Lagrange');
    expect(askedId('#/%E0%A4%A')).toBe('%E0%A4%A');
    expect(askedId('')).toBe('');
    expect(askedId(`#/${'x'.repeat(500)}`)).toHaveLength(64);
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

describe('params properties (seeded)', () => {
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
        PARAMS_SEED,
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
        PARAMS_SEED,
      );
    },
    PROPERTY_TIMEOUT_MS,
  );
});
