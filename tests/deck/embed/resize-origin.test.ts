import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { parseResizeOrigin } from '../../../src/deck/embed/resize-origin';

describe('parseResizeOrigin', () => {
  it('reads one exact origin, encoded or not', () => {
    expect(parseResizeOrigin('?embed&resize=https://course.example.edu')).toBe('https://course.example.edu');
    expect(parseResizeOrigin('?embed&resize=https%3A%2F%2Fcourse.example.edu')).toBe(
      'https://course.example.edu',
    );
    expect(parseResizeOrigin('?embed&resize=http://localhost:8080')).toBe('http://localhost:8080');
    expect(parseResizeOrigin('embed&resize=http://127.0.0.1:4183/')).toBe('http://127.0.0.1:4183'); // one final slash
    expect(parseResizeOrigin('?resize=HTTPS://Course.Example.EDU&embed')).toBe('https://course.example.edu');
    expect(parseResizeOrigin('?RESIZE=https://a.example')).toBe('https://a.example');
  });

  it('gives null without the parameter', () => {
    expect(parseResizeOrigin('')).toBeNull();
    expect(parseResizeOrigin('?embed')).toBeNull();
    expect(parseResizeOrigin('?embed&resizes=https://a.example')).toBeNull();
  });

  it('refuses anything that is not exactly one http(s) origin', () => {
    const refused = [
      '?resize',
      '?resize=',
      '?resize=*',
      '?resize=null',
      '?resize=course.example.edu',
      '?resize=//course.example.edu',
      '?resize=https://course.example.edu/page',
      '?resize=https://course.example.edu/?x=1',
      '?resize=https://course.example.edu#top',
      '?resize=https://user:pw@course.example.edu',
      '?resize=https://user@course.example.edu',
      '?resize=javascript:alert(1)',
      '?resize=data:text/html,hi',
      '?resize=file:///etc/passwd',
      '?resize=ftp://course.example.edu',
      '?resize=https://course.example.edu:443', // the browser's origin has no default port
      '?resize=https://a.example%20https://b.example',
      '?resize=https://a.example&resize=https://b.example', // two: which one?
      '?resize=%E0%A4%A',
      '?resize=https://a.example%5C@evil.example',
      '?resize=https://' + 'a'.repeat(300) + '.example',
    ];
    for (const s of refused) expect(parseResizeOrigin(s), s).toBeNull();
  });

  it('never throws, and what it gives is an origin that URL spells the same way', () => {
    fc.assert(
      fc.property(
        fc.oneof(
          fc.string(),
          fc.webUrl().map((u) => `?embed&resize=${u}`),
          fc.webUrl().map((u) => `?resize=${encodeURIComponent(u)}`),
        ),
        (s) => {
          const o = parseResizeOrigin(s);
          if (o !== null) {
            const u = new URL(o);
            expect(u.origin).toBe(o);
            expect(['http:', 'https:']).toContain(u.protocol);
          }
        },
      ),
      { seed: 20261221, numRuns: 3000 },
    );
  });

  it('accepts every plain origin fast-check makes', () => {
    fc.assert(
      fc.property(fc.webUrl({ withQueryParameters: false, withFragments: false }), (u) => {
        const origin = new URL(u).origin;
        expect(parseResizeOrigin(`?embed&resize=${encodeURIComponent(origin)}`)).toBe(origin);
      }),
      { seed: 20261222, numRuns: 1000 },
    );
  });
});
