import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { opensStudy, viewFromSearch, viewLink } from '../../../src/deck/url/study-route';

const phone = { width: 390, height: 844, coarse: true };
const laptop = { width: 1366, height: 768, coarse: false };
const tablet = { width: 768, height: 1024, coarse: true };

describe('viewFromSearch', () => {
  it('reads view=study and view=slides, any case, the last meaningful one winning', () => {
    expect(viewFromSearch('?view=study')).toBe('study');
    expect(viewFromSearch('view=STUDY')).toBe('study');
    expect(viewFromSearch('?lang=en&view=slides')).toBe('slides');
    expect(viewFromSearch('?view=deck')).toBe('slides');
    expect(viewFromSearch('?view=study&view=slides')).toBe('slides');
    expect(viewFromSearch('?view=slides&view=nonsense')).toBe('slides');
    expect(viewFromSearch('?%76iew=%73tudy')).toBe('study');
  });
  it('is null for anything else, malformed text included', () => {
    for (const s of [
      '',
      '?',
      '?view',
      '?view=',
      '?views=study',
      '?view=%E0%A4%A',
      '?%E0%A4%A=study',
      '?view=study2',
    ])
      expect(viewFromSearch(s), s).toBeNull();
    expect(viewFromSearch('?view=study&' + 'x'.repeat(9000))).toBeNull();
  });
  it('never throws on any text', () => {
    fc.assert(
      fc.property(fc.string({ maxLength: 200 }), (s) => {
        const v = viewFromSearch(s);
        expect(v === null || v === 'study' || v === 'slides').toBe(true);
      }),
      { seed: 14, numRuns: 2000 },
    );
  });
});

describe('opensStudy', () => {
  it('opens the study view when asked, on any screen', () => {
    expect(opensStudy('?view=study', 'deck', laptop)).toBe(true);
  });
  it('is the default on a phone, portrait or landscape, unless the slides are asked for', () => {
    expect(opensStudy('', 'deck', phone)).toBe(true);
    expect(opensStudy('', 'deck', { width: 844, height: 390, coarse: true })).toBe(true);
    expect(opensStudy('?view=slides', 'deck', phone)).toBe(false);
  });
  it('keeps the slides on a laptop, a tablet, a narrow window with a mouse', () => {
    expect(opensStudy('', 'deck', laptop)).toBe(false);
    expect(opensStudy('', 'deck', tablet)).toBe(false);
    expect(opensStudy('', 'deck', { width: 390, height: 844, coarse: false })).toBe(false);
  });
  it('never turns an embed, the speaker view or print into the study view', () => {
    for (const mode of ['embed', 'speaker', 'print'] as const) {
      expect(opensStudy('?view=study', mode, phone)).toBe(false);
      expect(opensStudy('', mode, phone)).toBe(false);
    }
  });
});

describe('viewLink', () => {
  it('keeps the course page words, drops the mode words, and adds the view', () => {
    expect(viewLink('https://x.org/deck/?embed&lang=en#/hermite?s=1', 'study', 'hermite', 's=1')).toBe(
      'https://x.org/deck/?lang=en&view=study#/hermite?s=1',
    );
    expect(viewLink('https://x.org/deck/?view=study#/title', 'slides', 'bezier', '')).toBe(
      'https://x.org/deck/?view=slides#/bezier',
    );
  });
});
