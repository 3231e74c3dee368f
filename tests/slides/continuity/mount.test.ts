import { describe, expect, it } from 'vitest';
import { continuityVerdict, orderText } from '../../../src/slides/continuity/mount';

describe('continuity words', () => {
  it('names the order and the first derivative that jumps', () => {
    expect(orderText(1, [0, 0, 9.68])).toBe('C1: P″ jumps by 9.68');
    expect(orderText(-1, [0.5, 0, 0])).toBe('none: P jumps by 0.50');
    expect(orderText(2, [0, 0, 0])).toBe('C2: P, P′, P″ all continuous');
  });
  it('answers the prediction from the order at the reveal', () => {
    expect(continuityVerdict('C2', 1)).toMatch(/^Not quite.*only C1/);
    expect(continuityVerdict('C1', 1)).toMatch(/^Right: only C1/);
    expect(continuityVerdict('C2', 2)).toMatch(/^Right: C2/);
    expect(continuityVerdict('C1', 0)).toMatch(/only C0/);
  });
});
