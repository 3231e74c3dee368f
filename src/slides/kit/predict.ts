import { choices } from './controls';
import { el } from './layout';
import type { KeysOfKind, ParamSpec, ParamValues } from './schema';
import type { SlideContext } from '../types';
import './predict.css';
import kitText from './text';

export interface PredictOptions<S extends ParamSpec> {
  /** The question, as the lecturer would ask the room. */
  question: string;
  /**
   * The student's prediction as an enum param (so the permalink carries it), with the words of each
   * option; an option `''` means "not answered yet" and is not offered.
   */
  guess?: { key: KeysOfKind<S, 'enum'>; legend: string; labels: Record<string, string> };
  /** The reveal step that shows the answer (default 1: the slide's first step). */
  step?: number;
  /** What the answer says about the prediction made, in the state at the reveal. */
  verdict?: (p: ParamValues<S>) => string;
}

/**
 * Predict, then reveal: a question, the student's own prediction (a choice here, or whatever the
 * slide lets them drag), then at reveal step `step` the answer. The slide draws its answer into the
 * returned `answer` box (shown from that step on, and always in print) and over its panels when
 * `ctx.step >= step`. The Reveal button asks the deck for the step, like → in the deck, so an embed
 * or a phone without a keyboard can reveal too.
 */
export function predict<S extends ParamSpec>(
  parent: HTMLElement,
  ctx: SlideContext<S>,
  o: PredictOptions<S>,
): { answer: HTMLElement } {
  const step = o.step ?? 1;
  // A region, not a <section>: reveal.js takes a slide holding a <section> for a vertical stack
  // (on its next sync, e.g. a resize) and turns the whole slide's pointer events off.
  const box = el('div', 'predict', parent);
  box.setAttribute('role', 'region');
  box.setAttribute('aria-label', kitText.predict.region);
  el('p', 'predict-question', box, o.question);
  if (o.guess) {
    const labels = Object.fromEntries(Object.entries(o.guess.labels).filter(([k]) => k !== ''));
    const fs = choices(box, ctx, o.guess.key, o.guess.legend, labels);
    fs.querySelector<HTMLInputElement>('input[value=""]')?.closest('label')?.remove();
  }
  const reveal = el('button', 'control-button predict-reveal', box, kitText.predict.reveal);
  reveal.type = 'button';
  reveal.addEventListener('click', () => ctx.requestStep(step));
  const answer = el('div', 'predict-answer', box);
  const verdict = o.verdict ? el('p', 'predict-verdict', answer) : null;
  const show = (): void => {
    const shown = ctx.print || ctx.step >= step;
    answer.hidden = !shown;
    reveal.hidden = shown;
    if (verdict && shown) {
      const text = o.verdict!(ctx.params);
      if (verdict.textContent !== text) verdict.textContent = text;
    }
  };
  ctx.onStep(show);
  ctx.onParams(show);
  show();
  return { answer };
}
