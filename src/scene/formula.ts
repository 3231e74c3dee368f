import katex from 'katex';

/**
 * A formula typeset by KaTeX into the DOM (its HTML-string output would need inline styles that
 * the CSP forbids to be injected as markup). Re-typesets only when the TeX changes, and keeps
 * the box's size between updates so that live numbers do not shake the layout.
 */
export class Formula {
  readonly el: HTMLElement;
  private tex = '';

  constructor(
    parent: HTMLElement,
    tex: string,
    private readonly display = true,
    className = '',
  ) {
    this.el = document.createElement(display ? 'div' : 'span');
    this.el.className = `formula${className ? ' ' + className : ''}`;
    parent.append(this.el);
    this.set(tex);
  }

  set(tex: string): void {
    if (tex === this.tex) return;
    this.tex = tex;
    try {
      katex.render(tex, this.el, { displayMode: this.display, throwOnError: false, output: 'html' });
    } catch {
      this.el.textContent = tex;
    }
  }
}

/** Typeset once into an element (static formulas in a slide's text). */
export function tex(parent: HTMLElement, source: string, display = false): HTMLElement {
  return new Formula(parent, source, display).el;
}

/** A number for a live matrix: fixed width so digits do not jump as they change. */
export function num(v: number, digits = 2): string {
  if (!Number.isFinite(v)) return '0';
  const s = v.toFixed(digits);
  return s === `-${(0).toFixed(digits)}` ? (0).toFixed(digits) : s;
}

/** A TeX bmatrix of numbers or strings. */
export function bmatrix(rows: readonly (readonly (number | string)[])[], digits = 2): string {
  return `\\begin{bmatrix}${rows
    .map((r) => r.map((v) => (typeof v === 'number' ? num(v, digits) : v)).join(' & '))
    .join(' \\\\ ')}\\end{bmatrix}`;
}
