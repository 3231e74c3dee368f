/** Layout pieces every slide uses, so that all slides look and behave alike. */

import './layout.css';

/** Main demo area (panels) on the left, a side column (text, formulas, controls) on the right. */
export function split(
  root: HTMLElement,
  side: 'narrow' | 'wide' = 'narrow',
): { main: HTMLElement; side: HTMLElement } {
  root.classList.add('split', `split-${side}`);
  const main = el('div', 'demo-main', root);
  const aside = el('div', 'demo-side', root);
  aside.setAttribute('data-prevent-swipe', '');
  return { main, side: aside };
}

/** Panels side by side (stacked when the slide reflows, by reflow.css). */
export function row(parent: HTMLElement, className = ''): HTMLElement {
  return el('div', `panel-row${className ? ' ' + className : ''}`, parent);
}

export function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  className: string,
  parent?: HTMLElement,
  text?: string,
): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text !== undefined) e.textContent = text;
  parent?.append(e);
  return e;
}

/** A paragraph of plain text. */
export function para(parent: HTMLElement, text: string, className = ''): HTMLParagraphElement {
  return el('p', className, parent, text);
}

/** A bullet list, as on the lecture's slide. */
export function bullets(parent: HTMLElement, items: readonly string[], className = ''): HTMLUListElement {
  const ul = el('ul', `bullets${className ? ' ' + className : ''}`, parent);
  for (const i of items) el('li', '', ul, i);
  return ul;
}

/** A live readout line: "label value", updated with .set(). */
export function readout(parent: HTMLElement, label: string): { el: HTMLElement; set(v: string): void } {
  const p = el('p', 'readout-line', parent);
  el('span', 'readout-label', p, label);
  const out = el('output', 'readout-value', p);
  return {
    el: p,
    set(v: string) {
      const text = keepTogether(v);
      if (out.textContent !== text) out.textContent = text;
    },
  };
}

/**
 * A readout never breaks inside a value: "s = 0.297", "16 %", "4.8 × 10⁻²" are joined by no-break
 * spaces, so a line wraps only between values (at "," "→" ";" and words).
 */
export function keepTogether(v: string): string {
  return v.replace(/ ([=≈×]) /g, '\u00a0$1\u00a0').replace(/(\d) (%|m\b|px\b|frames\b)/g, '$1\u00a0$2');
}

/**
 * Show an element from reveal step `step` on (question first, answer after); in print every step
 * is shown, since a page cannot be stepped.
 */
export function atStep(
  ctx: { step: number; print: boolean; onStep(cb: (s: number) => void): void },
  node: HTMLElement,
  step: number,
): void {
  const apply = (s: number): void => {
    node.hidden = !(ctx.print || s >= step);
  };
  apply(ctx.step);
  ctx.onStep(apply);
}

/** A small number as people write it: 4.8 × 10⁻², not the programmer's 4.8e-2 (1 digit after the point). */
export function scientific(v: number, digits = 1): string {
  if (!Number.isFinite(v)) return '—';
  if (v === 0) return '0';
  const [mant, exp] = v.toExponential(digits).split('e') as [string, string];
  const e = Number(exp);
  if (e === 0) return mant;
  const sup = String(Math.abs(e)).replace(/\d/g, (d) => '⁰¹²³⁴⁵⁶⁷⁸⁹'[Number(d)]!);
  return `${mant.replace('-', '−')} × 10${e < 0 ? '⁻' : ''}${sup}`;
}
