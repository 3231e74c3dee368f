import { describe, expect, it } from 'vitest';
import { noteBlock, noteBlocks } from '../../../src/deck/study/notes';
import zh from '../../../src/slides/keyframing/text.zh-TW';
import splines from '../../../src/slides/splines/text.zh-TW';
import problem from '../../../src/slides/interpolation-problem/text.zh-TW';
import path from '../../../src/slides/path-through-points/text.zh-TW';

/** The study view reads the zh-TW notes' questions as it reads the English ones (提問：…？（答案）). */
describe('study notes in zh-TW', () => {
  it('finds the question and its answer in full-width punctuation', () => {
    const b = noteBlocks(zh.notes).at(-1)!;
    expect(b.kind).toBe('ask');
    if (b.kind !== 'ask') return;
    expect(b.questions[0]!.question).toBe('中間影格為零時，播放起來是什麼樣子？');
    expect(b.questions[0]!.answer).toBe('從一個關鍵影格跳到下一個：也就是傳統的「姿勢測試」。');
    expect(b.after).toBe('接著拖曳一個關鍵影格，看它附近的每個中間影格跟著移動。');
  });

  it('keeps nested full-width parentheses inside an answer', () => {
    const b = noteBlocks(splines.notes).at(-1)!;
    expect(b.kind).toBe('ask');
    if (b.kind !== 'ask') return;
    expect(b.questions[0]!.answer).toContain('（兩端）');
  });

  it('reads 先問：… 再揭曉：… and 「……，然後提問：」', () => {
    const b = noteBlocks(problem.notes).at(-1)!;
    expect(b.kind).toBe('ask');
    if (b.kind === 'ask') expect(b.questions[0]!.answer).toMatch(/^我們需要一種平滑/);
    const c = noteBlocks(path.notes).at(-1)!;
    expect(c.kind).toBe('ask');
    if (c.kind === 'ask') expect(c.before).toBe('在第一階段把一個點拖到遠處。');
  });

  it('leaves English notes as they were', () => {
    const b = noteBlock('Ask: why? (Because.) Then drag.');
    expect(b).toEqual({
      kind: 'ask',
      before: '',
      questions: [{ question: 'Why?', answer: 'Because.' }],
      after: 'Then drag.',
    });
  });
});
