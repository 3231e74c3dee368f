import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { closestId, editDistance } from '../../../src/deck/url/suggest';

/** Plain Levenshtein by recursion with memo: the independent reference (no swaps). */
function levenshtein(a: string, b: string): number {
  const memo = new Map<string, number>();
  const go = (i: number, j: number): number => {
    if (i === 0) return j;
    if (j === 0) return i;
    const k = `${i},${j}`;
    const m = memo.get(k);
    if (m !== undefined) return m;
    const d = Math.min(
      go(i - 1, j) + 1,
      go(i, j - 1) + 1,
      go(i - 1, j - 1) + (a[i - 1] === b[j - 1] ? 0 : 1),
    );
    memo.set(k, d);
    return d;
  };
  return go(a.length, b.length);
}

describe('editDistance', () => {
  it('counts the edits of known pairs exactly', () => {
    expect(editDistance('', '')).toBe(0);
    expect(editDistance('', 'abc')).toBe(3);
    expect(editDistance('abc', '')).toBe(3);
    expect(editDistance('kitten', 'sitting')).toBe(3);
    expect(editDistance('lagrange-wigle', 'lagrange-wiggle')).toBe(1);
    expect(editDistance('hemrite', 'hermite')).toBe(1); // one swap
    expect(editDistance('ca', 'abc')).toBe(3); // optimal string alignment, not unrestricted Damerau
  });

  it('is symmetric, zero only on equal strings, and never above Levenshtein nor below it by more than swaps allow', () => {
    fc.assert(
      fc.property(fc.string({ maxLength: 12 }), fc.string({ maxLength: 12 }), (a, b) => {
        const d = editDistance(a, b);
        const l = levenshtein(a, b);
        expect(editDistance(b, a)).toBe(d);
        expect(d === 0).toBe(a === b);
        expect(d).toBeLessThanOrEqual(l);
        expect(d).toBeGreaterThanOrEqual(Math.ceil(l / 2));
        expect(d).toBeGreaterThanOrEqual(Math.abs(a.length - b.length));
      }),
      { seed: 15, numRuns: 500 },
    );
  });

  it('equals Levenshtein on strings without a repeated character pair to swap', () => {
    fc.assert(
      fc.property(fc.string({ maxLength: 10 }), fc.string({ maxLength: 10 }), (a, b) => {
        const swaps = [...a].some((_, i) => i > 0 && b.includes(a[i]! + a[i - 1]!));
        if (!swaps) expect(editDistance(a, b)).toBe(levenshtein(a, b));
      }),
      { seed: 16, numRuns: 500 },
    );
  });
});

describe('closestId', () => {
  const ids = ['title', 'keyframing', 'lagrange-wiggle', 'hermite', 'hermite-matrix', 'catmull-rom'];

  it('finds the id one typo away', () => {
    expect(closestId('lagrange-wigle', ids)).toBe('lagrange-wiggle');
    expect(closestId('Hermit', ids)).toBe('hermite');
    expect(closestId(' catmul-rom ', ids)).toBe('catmull-rom');
    expect(closestId('keyfarming', ids)).toBe('keyframing');
  });

  it('suggests nothing for text that is not near any id', () => {
    expect(closestId('', ids)).toBeNull();
    expect(closestId('xyz', ids)).toBeNull();
    expect(closestId('../../etc', ids)).toBeNull();
    expect(closestId('lagrange-polynomials-are-bad', ids)).toBeNull();
  });

  it('a tie goes to the id first in lecture order', () => {
    expect(closestId('hermite-m', ['hermite', 'hermite-matrix'])).toBe('hermite');
    expect(closestId('ab', ['ac', 'ad'])).toBe('ac');
  });

  it('an id asked for exactly is its own suggestion', () => {
    fc.assert(
      fc.property(fc.constantFrom(...ids), (id) => closestId(id, ids) === id),
      { seed: 17 },
    );
  });
});
