import { describe, expect, it } from 'vitest';
import { decades, formatTick, niceTicks } from '../../../src/scene/plot/ticks';

describe('niceTicks', () => {
  it('steps by 1, 2, 2.5 or 5 times a power of ten and covers the range', () => {
    expect(niceTicks(0, 1)).toEqual([0, 0.2, 0.4, 0.6, 0.8, 1]);
    expect(niceTicks(-12, 12)).toEqual([-10, -5, 0, 5, 10]);
    expect(niceTicks(0, 2.5)).toEqual([0, 0.5, 1, 1.5, 2, 2.5]);
    expect(niceTicks(0, 0.3)).toEqual([0, 0.1, 0.2, 0.3]);
  });
  it('gives one tick for an empty or broken range', () => {
    expect(niceTicks(1, 1)).toEqual([1]);
    expect(niceTicks(0, Number.NaN)).toEqual([0]);
  });
});

describe('decades and formatTick', () => {
  it('lists the powers of ten in a log range and writes them as 10 with a superscript', () => {
    expect(decades([1e-4, 1])).toEqual([1e-4, 1e-3, 1e-2, 1e-1, 1]);
    expect(formatTick(1e-4)).toBe('10⁻⁴');
    expect(formatTick(1e5)).toBe('10⁵');
  });
  it('writes other numbers short and without float noise', () => {
    expect(formatTick(0)).toBe('0');
    expect(formatTick(0.1 + 0.2)).toBe('0.3');
    expect(formatTick(2.5e-5)).toBe('2.5e-5');
    expect(formatTick(-1.5)).toBe('-1.5');
  });
});
