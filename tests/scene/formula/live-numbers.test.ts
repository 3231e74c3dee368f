import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { frameKey, KATEX_OPTIONS, liveNumbers, markedTex } from '../../../src/scene/formula/live-numbers';

describe('liveNumbers with \\live', () => {
  it('takes a marked integer out of the frame, in order with the decimals around it', () => {
    const { frame, values } = liveNumbers(
      '\\underbrace{\\live{40}}_{n} \\times 3 \\times \\live{-12} = 0.50',
    );
    expect(values).toEqual(['40', '-12', '0.50']);
    expect(frame).toBe('\\underbrace{\uE000}_{n} \\times 3 \\times \uE000 = \uE000');
  });

  it('gives one frame for every count, so one typesetting serves them all', () => {
    expect(liveNumbers('\\underbrace{\\live{1}}_{a}').frame).toBe(
      liveNumbers('\\underbrace{\\live{4000}}_{a}').frame,
    );
  });

  it('typesets a marked integer as the number itself, in its own marked group', () => {
    const { frame, values } = liveNumbers('\\underbrace{\\live{40}}_{\\text{blades}}');
    const html = katex.renderToString(markedTex(frame, values), {
      ...KATEX_OPTIONS,
      throwOnError: true,
      displayMode: true,
    });
    expect(html).toContain('data-kv="0"');
    expect(html).toMatch(/>40</);
    expect(html).not.toContain('live');
  });
});

describe('frameKey', () => {
  it('tells a display formula from an inline one of the same TeX', () => {
    expect(frameKey('a', true)).not.toBe(frameKey('a', false));
  });
  it("tells matrix rows stretched apart from KaTeX's own spacing, and 1 from no stretch at all", () => {
    expect(frameKey('a', true, 1.4)).toBe('1.4|Da');
    expect(frameKey('a', true, 1)).toBe(frameKey('a', true));
  });
});
