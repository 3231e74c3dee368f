/**
 * A slide's speaker notes as a student reads them in the study view. The notes are written for the
 * lecturer ("Ask: … ? (answer)"); here each such question becomes a question the student can think
 * about, with its answer hidden until asked for. Plain text in, plain text out (the page sets it as
 * textContent, never as HTML).
 */

export interface Question {
  readonly question: string;
  /** The answer the notes give, or null when they give none. */
  readonly answer: string | null;
}

export type NoteBlock =
  | { readonly kind: 'prose'; readonly text: string }
  | {
      readonly kind: 'ask';
      /** The paragraph's text before the question (an instruction: "Drag a point far away"). */
      readonly before: string;
      readonly questions: readonly Question[];
      /** What follows the last answer ("Then drag a point: …"). */
      readonly after: string;
    };

/**
 * Where the notes turn to the room: "Ask:", "Ask first:", "ask the room:", "Ask the class:", "Ask
 * before revealing:"; in Chinese notes 提問：, 先問：, 問全班：, 揭曉前先問： (docs/translating.md).
 */
const ASK =
  /\bask(?: first| the room| the class| before revealing)?\s*:\s*|(?:揭曉前先問|問全班|先問|提問)：\s*/i;
/** The notes' way of giving the answer of a question without parentheses ("Then reveal:", 再揭曉：). */
const THEN_REVEAL = /^\s*(?:Then reveal:|再揭曉：)\s*/;
/** A question ends at ? or the full-width ？; its answer is in ( ) or （ ）. */
const QUESTION = /[?？]/;
const isOpen = (c: string | undefined): boolean => c === '(' || c === '（';
const isClose = (c: string | undefined): boolean => c === ')' || c === '）';
/** The next ? or ？ in `text` from `from`, or -1. */
function nextQuestion(text: string, from: number): number {
  const m = QUESTION.exec(text.slice(from));
  return m ? from + m.index : -1;
}

/** `text[open]` is "(": the index of its matching ")", or -1. */
function closing(text: string, open: number): number {
  let depth = 0;
  for (let i = open; i < text.length; i++) {
    if (isOpen(text[i])) depth++;
    else if (isClose(text[i]) && --depth === 0) return i;
  }
  return -1;
}

/** "and: where is …" → "Where is …": a question read on its own. */
function asQuestion(s: string): string {
  const t = s
    .trim()
    .replace(/^(?:and|then)\s*:\s*/i, '')
    .replace(/^and\s+/i, '')
    .replace(/^(?:還有|另外)：/, '');
  return t.charAt(0).toUpperCase() + t.slice(1);
}

/**
 * The questions of the text after an "Ask:" and what is left after the last answer. A question is
 * the text up to a "?" followed by its answer in parentheses (or by "Then reveal: <answer>"); a "?"
 * with no answer after it is asked together with the next ("what does a flat piece mean? And a
 * steep one? (…)").
 */
function questionsOf(text: string): { questions: Question[]; after: string } {
  const questions: Question[] = [];
  let from = 0;
  let q = nextQuestion(text, 0);
  while (q >= 0) {
    const rest = text.slice(q + 1);
    const paren = /^\s*[(（]/.exec(rest);
    if (paren) {
      const open = q + paren[0].length;
      const close = closing(text, open);
      if (close < 0) break;
      questions.push({
        question: asQuestion(text.slice(from, q + 1)),
        answer: text.slice(open + 1, close).trim(),
      });
      from = close + 1;
      if (text[from] === '.' || text[from] === '。') from++;
      q = nextQuestion(text, from);
      continue;
    }
    const reveal = THEN_REVEAL.exec(rest);
    if (reveal) {
      const answer = rest.slice(reveal[0].length).trim();
      questions.push({
        question: asQuestion(text.slice(from, q + 1)),
        answer: answer.charAt(0).toUpperCase() + answer.slice(1),
      });
      return { questions, after: '' };
    }
    q = nextQuestion(text, q + 1);
  }
  return { questions, after: text.slice(from).trim() };
}

/** One paragraph of notes → prose, or a question block when it asks the room something it answers. */
export function noteBlock(paragraph: string): NoteBlock {
  const text = paragraph.trim().replace(/\s+/g, ' ');
  const m = ASK.exec(text);
  if (!m) return { kind: 'prose', text };
  const { questions, after } = questionsOf(text.slice(m.index + m[0].length));
  if (!questions.some((q) => q.answer !== null)) return { kind: 'prose', text };
  let before = text.slice(0, m.index).trim();
  // "Drag a point far away and ask: …" → "Drag a point far away."
  if (/\s+and$/i.test(before)) before = `${before.replace(/\s+and$/i, '')}.`;
  // 「……，然後提問：」 → 「……。」
  else if (/[，,]?\s*然後$/.test(before)) before = `${before.replace(/[，,]?\s*然後$/, '')}。`;
  return { kind: 'ask', before, questions, after };
}

/** Notes (paragraphs separated by blank lines) → the blocks the study view shows. */
export function noteBlocks(notes: string): NoteBlock[] {
  if (typeof notes !== 'string') return [];
  return notes
    .split(/\n\s*\n/)
    .map((p) => p.trim())
    .filter((p) => p !== '')
    .map(noteBlock);
}
