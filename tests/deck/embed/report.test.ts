import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { reportOrigin, resultMessage } from '../../../src/deck/embed/report';
import { parseResizeOrigin } from '../../../src/deck/embed/resize-origin';

describe('reportOrigin', () => {
  it('accepts a bare http(s) origin, encoded or not, with a port or a trailing slash', () => {
    expect(reportOrigin('?embed&report=https://lms.example.edu')).toBe('https://lms.example.edu');
    expect(reportOrigin('?embed&report=https%3A%2F%2Flms.example.edu%3A8443')).toBe(
      'https://lms.example.edu:8443',
    );
    expect(reportOrigin('?report=http://localhost:5173/&embed')).toBe('http://localhost:5173');
    // a default port is not part of the origin: the serialised origin drops it, so the text must too
    expect(reportOrigin('?report=https://a.example:443')).toBeNull();
  });
  it('refuses everything else: missing, empty, a path, a query, credentials, *, other schemes, junk', () => {
    for (const q of [
      '?embed',
      '?embed&report=',
      '?report=*',
      '?report=https://lms.example.edu/course/3',
      '?report=https://lms.example.edu?x=1',
      '?report=https://user:pw@lms.example.edu',
      '?report=javascript:alert(1)',
      '?report=file:///etc/passwd',
      '?report=data:text/html,x',
      '?report=lms.example.edu',
      '?report=null',
      `?report=https://${'a'.repeat(400)}.edu`,
      '?report=%E0%A4%A',
    ])
      expect(reportOrigin(q), q).toBeNull();
  });
  it('gives the host as the URL parser normalises it (case), and refuses the word twice', () => {
    expect(reportOrigin('?report=https://LMS.example.edu')).toBe('https://lms.example.edu');
    expect(reportOrigin('?REPORT=https://lms.example.edu')).toBe('https://lms.example.edu');
    expect(reportOrigin('?report=https://a.example&report=https://b.example')).toBeNull();
    expect(reportOrigin('?report=https://a.example+https://b.example')).toBeNull();
  });
  it('follows the one rule the embed’s height follows (origin-param.ts), for any query', () => {
    fc.assert(
      fc.property(
        fc.oneof(
          fc.string(),
          fc.webUrl().map((u) => `?embed&resize=${u}`),
          fc.webUrl().map((u) => `?resize=${encodeURIComponent(u)}&x`),
        ),
        (s) => {
          expect(reportOrigin(s.replace(/resize/gi, 'report'))).toBe(
            parseResizeOrigin(s.replace(/report/gi, 'resize')),
          );
        },
      ),
      { seed: 20261223, numRuns: 1000 },
    );
  });
});

describe('resultMessage', () => {
  it('builds the message from a well-formed detail, nothing else', () => {
    expect(resultMessage({ exercise: 'bezier-g1', correct: true, attempts: 2, extra: 'dropped' })).toEqual({
      type: 'keyframing:result',
      exercise: 'bezier-g1',
      correct: true,
      attempts: 2,
    });
  });
  it('refuses malformed details', () => {
    for (const d of [
      null,
      1,
      'x',
      {},
      { exercise: 'A B', correct: true, attempts: 1 },
      { exercise: 'a', correct: 'yes', attempts: 1 },
      { exercise: 'a', correct: false, attempts: 0 },
      { exercise: 'a', correct: false, attempts: 1.5 },
    ])
      expect(resultMessage(d)).toBeNull();
  });
});
