import { describe, expect, it } from 'vitest';
import { noteBlock, noteBlocks } from '../../../src/deck/study/notes';
import { slides } from '../../../src/slides/index';

describe('noteBlock', () => {
  it('keeps a paragraph that asks nothing as prose, whitespace folded', () => {
    expect(noteBlock('  Say what a key is.\n Then drag it. ')).toEqual({
      kind: 'prose',
      text: 'Say what a key is. Then drag it.',
    });
  });
  it('turns "Ask: …? (…)" into a question with its answer, nested parentheses kept', () => {
    expect(
      noteBlock(
        'Ask: why? (Because.) And: where is the slope at u = 0? (Along p1p2: dy/dx = (y2 − y1)/(x2 − x1).)',
      ),
    ).toEqual({
      kind: 'ask',
      before: '',
      questions: [
        { question: 'Why?', answer: 'Because.' },
        { question: 'Where is the slope at u = 0?', answer: 'Along p1p2: dy/dx = (y2 − y1)/(x2 − x1).' },
      ],
      after: '',
    });
  });
  it('keeps the instruction before the question and the text after the last answer', () => {
    expect(
      noteBlock(
        'Drag a point far away in stage one and ask: why do the dots spread out? (u is not distance.) Then drag again: what now?',
      ),
    ).toEqual({
      kind: 'ask',
      before: 'Drag a point far away in stage one.',
      questions: [{ question: 'Why do the dots spread out?', answer: 'u is not distance.' }],
      after: 'Then drag again: what now?',
    });
  });
  it('asks two questions together when one answer follows both', () => {
    const b = noteBlock(
      'Ask: what does a flat piece of s(t) mean for the object? And a steep one? (Standing still; moving fast.)',
    );
    expect(b).toEqual({
      kind: 'ask',
      before: '',
      questions: [
        {
          question: 'What does a flat piece of s(t) mean for the object? And a steep one?',
          answer: 'Standing still; moving fast.',
        },
      ],
      after: '',
    });
  });
  it('reads "Ask first: …? Then reveal: …" and the other phrasings of the notes', () => {
    expect(
      noteBlock('Ask first: which would an animator want? Then reveal: we need smooth interpolation.'),
    ).toMatchObject({
      questions: [{ question: 'Which would an animator want?', answer: 'We need smooth interpolation.' }],
    });
    for (const lead of ['Ask the room:', 'ask the class:', 'Ask before revealing:'])
      expect(noteBlock(`${lead} who? (Us.)`)).toMatchObject({
        kind: 'ask',
        questions: [{ question: 'Who?', answer: 'Us.' }],
      });
  });
  it('leaves a question with no answer in the notes as prose', () => {
    const t =
      'Ask: how long would a thousand blades of grass take to keyframe? That is why grass is simulated.';
    expect(noteBlock(t)).toEqual({ kind: 'prose', text: t });
    expect(noteBlock('Ask: unbalanced? (never closed')).toEqual({
      kind: 'prose',
      text: 'Ask: unbalanced? (never closed',
    });
  });
});

describe('noteBlocks of the lecture', () => {
  it('splits on blank lines and drops empty paragraphs', () => {
    expect(noteBlocks('a\n\n\n  \n\nb')).toEqual([
      { kind: 'prose', text: 'a' },
      { kind: 'prose', text: 'b' },
    ]);
  });
  it('finds the questions the notes ask the room, each with its answer', () => {
    let asked = 0;
    for (const s of slides) {
      for (const b of noteBlocks(s.notes)) {
        if (b.kind !== 'ask') continue;
        for (const q of b.questions) {
          asked++;
          expect(q.question, s.id).toMatch(/\?$/);
          expect(q.question.length, s.id).toBeGreaterThan(8);
          expect(q.answer?.length ?? 0, s.id).toBeGreaterThan(2);
        }
      }
    }
    // 41 slides; all but a few ask the room something with an answer, several ask two things.
    expect(asked).toBeGreaterThanOrEqual(40);
  });
});
