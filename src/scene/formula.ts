import { typesetDone } from './typeset';
import './formula.css';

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
    typesetDone();
  });
  return loading;
}

/**
 * The live numbers of a formula: every decimal literal (`-1.25`, `0.50`; what `num` writes) not
 * directly after `^` or `_`, and the TeX around them. Two formulas with the same `frame` differ
 * only in these numbers. Integers stay in the frame: they are indices and exponents far more often
 * than live values.
 */
export function liveNumbers(tex: string): { frame: string; values: string[] } {
  const values: string[] = [];
  const frame = tex.replace(/(^|[^^_\d.])(-?\d+\.\d+)/g, (_m, before: string, v: string) => {
    values.push(v);
    return `${before}\uE000`;
  });
  return { frame, values };
}

/** The TeX that KaTeX typesets: each live number in its own marked group, to be found again. */
export function markedTex(frame: string, values: readonly string[]): string {
  let i = 0;
  return frame.replace(/\uE000/g, () => `\\htmlData{kv=${i}}{${values[i++]}}`);
}

/** A live number as KaTeX shows it: with a true minus sign. */
export function shownNumber(v: string): string {
  return v.replace('-', '\u2212');
}

/**
 * A formula typeset by KaTeX into the DOM (its HTML-string output would need inline styles that
 * the CSP forbids to be injected as markup), and kept current cheaply: when only its numbers
 * change (a drag), the numbers are rewritten in place instead of typesetting again, which took
 * 5-15 ms a formula in software; any other change typesets anew.
 */
export class Formula {
  readonly el: HTMLElement;
  private tex = '';
  private frame: string | null = null;
  private values: string[] = [];
  private slots: HTMLElement[] = [];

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
    if (katex && this.frame !== null) {
      const { frame, values } = liveNumbers(tex);
      if (frame === this.frame && values.length === this.slots.length) {
        for (let i = 0; i < values.length; i++) {
          if (values[i] !== this.values[i]) this.slots[i]!.textContent = shownNumber(values[i]!);
        }
        this.values = values;
        return;
      }
    }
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
    const { frame, values } = liveNumbers(this.tex);
    this.frame = null;
    try {
      katex.render(markedTex(frame, values), this.el, {
        displayMode: this.display,
        throwOnError: false,
        output: 'html',
        trust: (t) => t.command === '\\htmlData',
        strict: 'ignore',
      });
      // KaTeX lays a matrix out column by column: find each number by its mark, not by DOM order.
      const slots: HTMLElement[] = [];
      for (const e of this.el.querySelectorAll<HTMLElement>('[data-kv]')) slots[Number(e.dataset.kv)] = e;
      // Numbers KaTeX could not mark (inside an error, say) leave the formula on full typesetting.
      if (slots.length === values.length && values.every((_, i) => slots[i])) {
        this.frame = frame;
        this.values = values;
        this.slots = slots;
      }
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
