import katex from 'katex';
import { describe, expect, it } from 'vitest';
import { liveNumbers, markedTex, rowStretch, shownNumber } from '../../../src/scene/formula/formula';

describe('liveNumbers', () => {
  it('takes out every decimal literal and keeps integers, exponents and subscripts in the frame', () => {
    const { frame, values } = liveNumbers('P_x(0) = d_x = -1.60 \\\\ a^2 + 3a = 0.25, u^0.5, x_1.5');
    expect(values).toEqual(['-1.60', '0.25']);
    expect(frame).toBe('P_x(0) = d_x = \uE000 \\\\ a^2 + 3a = \uE000, u^0.5, x_1.5');
  });

  it('gives the same frame for two states of one formula, and a different one when the TeX changes', () => {
    const a = liveNumbers('\\begin{bmatrix}1.00 & -2.50\\end{bmatrix}');
    const b = liveNumbers('\\begin{bmatrix}-0.75 & 12.00\\end{bmatrix}');
    expect(a.frame).toBe(b.frame);
    expect(b.values).toEqual(['-0.75', '12.00']);
    expect(liveNumbers('\\begin{pmatrix}1.00\\end{pmatrix}').frame).not.toBe(a.frame);
  });

  it('round-trips: marking then removing the marks gives the TeX back', () => {
    const tex = "a_x = 2(P_x(0) - P_x(1)) + P'_x(0) + P'_x(1) = -3.14";
    const { frame, values } = liveNumbers(tex);
    let i = 0;
    expect(frame.replace(/\uE000/g, () => values[i++]!)).toBe(tex);
  });
});

describe('markedTex', () => {
  it('typesets with KaTeX without an error, one marked group per live number, in order', () => {
    const tex =
      "\\begin{aligned}P_x(0) &= d_x &&= -1.60\\\\ P'_x(1) &= 3a_x + 2b_x + c_x &&= 2.10\\end{aligned}";
    const { frame, values } = liveNumbers(tex);
    const html = katex.renderToString(markedTex(frame, values), {
      displayMode: true,
      throwOnError: true,
      output: 'html',
      trust: (t) => t.command === '\\htmlData',
      strict: 'ignore',
    });
    expect(html).not.toContain('katex-error');
    expect([...html.matchAll(/data-kv="(\d+)"/g)].map((m) => m[1])).toEqual(['0', '1']);
  });

  it('marks every number of a matrix, which KaTeX lays out column by column', () => {
    const { frame, values } = liveNumbers('\\begin{bmatrix}0.42 & 1.00 \\\\ 4.00 & -2.00\\end{bmatrix}');
    const html = katex.renderToString(markedTex(frame, values), {
      throwOnError: true,
      trust: true,
      strict: 'ignore',
    });
    const order = [...html.matchAll(/data-kv="(\d+)"/g)].map((m) => Number(m[1]));
    expect(order).toEqual([0, 2, 1, 3]);
  });

  it('marks numbers inside \\text as well', () => {
    const { frame, values } = liveNumbers('\\text{length } 1.25');
    const html = katex.renderToString(markedTex(frame, values), {
      throwOnError: true,
      trust: true,
      strict: 'ignore',
    });
    expect(html).toContain('data-kv="0"');
  });
});

describe('shownNumber', () => {
  it('writes the minus sign as U+2212, as KaTeX does', () => {
    expect(shownNumber('-0.50')).toBe('\u22120.50');
    expect(shownNumber('0.50')).toBe('0.50');
  });
});

describe('rowStretch', () => {
  it("leaves a matrix whose entries have KaTeX's own line height (1.2 em) as it is", () => {
    expect(rowStretch(1.2 * 32.67, 32.67)).toBe(1);
    expect(rowStretch(20, 32.67)).toBe(1);
  });

  it('spreads the rows at least as far apart as a touch-sized entry is tall, with room to spare', () => {
    // rows are 1.2 em × stretch apart
    for (const [lh, fs] of [
      [70.97, 32.67],
      [70.97, 31.46],
      [44, 16],
      [100, 20],
    ] as const) {
      const s = rowStretch(lh, fs);
      expect(1.2 * fs * s).toBeGreaterThanOrEqual(lh * 1.08);
      expect(1.2 * fs * s).toBeLessThan(lh * 1.08 + 1.2 * fs * 0.01 + 1e-9);
    }
  });

  it('gives 1 for sizes it cannot use (normal line height is NaN, a hidden element 0)', () => {
    expect(rowStretch(Number.NaN, 30)).toBe(1);
    expect(rowStretch(70, 0)).toBe(1);
    expect(rowStretch(70, Number.NaN)).toBe(1);
  });
});
