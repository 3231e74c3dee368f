import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { embedSnippet, formatHash, parseHash } from '../../src/slides/hash';

const SEED = { seed: 20261214, numRuns: 10000 } as const;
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
