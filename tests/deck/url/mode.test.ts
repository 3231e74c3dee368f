import { describe, expect, it } from 'vitest';
import { modeFromSearch } from '../../../src/deck/url/mode';

describe('modeFromSearch', () => {
  it('reads the mode words of the query', () => {
    expect(modeFromSearch('')).toBe('deck');
    expect(modeFromSearch('?embed')).toBe('embed');
    expect(modeFromSearch('?speaker')).toBe('speaker');
    expect(modeFromSearch('?print-pdf')).toBe('print');
    expect(modeFromSearch('?x=1&EMBED=')).toBe('embed');
  });
  it('ignores anything else', () => {
    expect(modeFromSearch('?embedded')).toBe('deck');
    expect(modeFromSearch('?%E0%A4%A')).toBe('deck');
  });
});
