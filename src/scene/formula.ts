type Katex = typeof import('katex').default;

let katex: Katex | null = null;
const waiting = new Set<Formula>();
let loading: Promise<void> | null = null;

/**
 * KaTeX (and its stylesheet) load on first use: the title slide needs neither, and they are a third
 * of the deck's script. Formulas created before it arrives are typeset as soon as it does.
 */
export function katexReady(): Promise<void> {
  loading ??= Promise.all([import('katex'), import('katex/dist/katex.min.css')]).then(([m]) => {
    katex = m.default;
    for (const f of waiting) f.render();
    waiting.clear();
  });
  return loading;
}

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
    this.render();
  }

  /** Typeset the current TeX (called again when KaTeX arrives). */
  render(): void {
    if (!katex) {
      if (!this.el.firstChild) this.el.textContent = ' ';
      waiting.add(this);
      void katexReady();
      return;
    }
    try {
      katex.render(this.tex, this.el, { displayMode: this.display, throwOnError: false, output: 'html' });
    } catch {
      this.el.textContent = this.tex;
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
