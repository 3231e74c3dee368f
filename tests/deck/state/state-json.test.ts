import { describe, expect, it } from 'vitest';
import { parseParams, serializeParams } from '../../../src/deck/url/codec';
import { clampParams, defaults } from '../../../src/deck/state/values';
import { slides } from '../../../src/slides/index';
import { fuzzQueries, type Field } from '../../browser/lib/fuzz';

/**
 * "Copy state" (the toolbar): a slide's state as JSON, the same fields and values as its permalink.
 * For every slide, the JSON of a state read from a permalink comes back through clampParams (the
 * deck's validation of untrusted values) as the same state, with the same permalink.
 */
describe('slide state as JSON', () => {
  it('covers every slide', () => expect(slides.length).toBeGreaterThan(40));
  for (const [n, slide] of slides.entries()) {
    it(`${slide.id}: JSON round-trips to the same state and permalink (defaults and 30 seeded permalinks)`, () => {
      const queries = [
        serializeParams(slide.params, defaults(slide.params)),
        ...fuzzQueries(slide.params as unknown as Record<string, Field>, 20261221 + n, 30),
      ];
      for (const q of queries) {
        const values = parseParams(slide.params, q);
        const back = clampParams(slide.params, JSON.parse(JSON.stringify(values, null, 2)));
        expect(back, q).toEqual(values);
        expect(serializeParams(slide.params, back)).toBe(serializeParams(slide.params, values));
      }
    });
  }
});
