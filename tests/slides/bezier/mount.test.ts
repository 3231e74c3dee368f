import { describe, expect, it } from 'vitest';
import { slopeText } from '../../../src/slides/bezier/mount';

describe('slopeText', () => {
  it('never shows Infinity or NaN', () => {
    expect(slopeText([0, 1])).toBe('vertical');
    expect(slopeText([0, 0])).toBe('none (p1 = p2)');
    expect(slopeText([2, 1])).toBe('0.50');
  });
});
