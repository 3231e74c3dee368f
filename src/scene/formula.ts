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
 * How far to stretch a matrix's rows (KaTeX's \\arraystretch) so that entries whose CSS line
 * height is `lineHeight` do not overlap the next row: KaTeX puts rows 1.2 em apart at stretch 1.
 * A touch-sized entry (the reflowing layout makes each one a 44 px target) needs rows that far
 * apart; an ordinary one (line height 1.2 em, or unknown) leaves the matrix as it was.
 */
export function rowStretch(lineHeight: number, fontSize: number): number {
  if (!(lineHeight > 0) || !(fontSize > 0)) return 1;
  const s = lineHeight / (1.2 * fontSize);
  // 8 % more than touching: an entry in KaTeX's math italic (s, p_i) stands a little taller than
  // its line height around the main font's baseline, and two rows' boxes must still not meet
  return s > 1.001 ? Math.ceil(s * 1.08 * 100) / 100 : 1;
}

/** Formulas with pointable matrix entries (kit/matrix-entries.ts), re-fitted when the layout changes. */
const entryFormulas = new Set<Formula>();
let layoutWatch: MutationObserver | null = null;
function watchLayout(f: Formula): void {
  entryFormulas.add(f);
  // The reflowing layout is a class on the root (deck/reflow.ts); its CSS sizes the entries.
  layoutWatch ??= new MutationObserver(() => {
    for (const g of entryFormulas) {
      if (g.el.isConnected) g.refit();
      else entryFormulas.delete(g);
    }
  });
  layoutWatch.observe(document.documentElement, { attributes: true, attributeFilter: ['class'] });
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
  /** \\arraystretch of the last typesetting (rowStretch of its entries). */
  private stretch = 1;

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
    this.typeset();
    if (!this.tex.includes('\\htmlData{entry=')) return;
    watchLayout(this);
    // measured once the caller's code has run: a slide often sets the formula's font size just
    // after creating it, and the row spacing depends on it
    queueMicrotask(() => this.refit());
  }

  /** Typeset again if the entries' CSS size asks for other row spacing than they were set with. */
  refit(): void {
    const e = this.el.querySelector('[data-entry]');
    if (!e) return;
    const cs = getComputedStyle(e);
    const s = rowStretch(parseFloat(cs.lineHeight), parseFloat(cs.fontSize));
    if (s === this.stretch) return;
    this.stretch = s;
    this.typeset();
    typesetDone(); // the page below the formula moved
  }

  private typeset(): void {
    if (!katex) return;
    const { frame, values } = liveNumbers(this.tex);
    this.frame = null;
    try {
      katex.render(markedTex(frame, values), this.el, {
        displayMode: this.display,
        throwOnError: false,
        output: 'html',
        trust: (t) => t.command === '\\htmlData',
        strict: 'ignore',
        // every matrix of the formula, so a tagged M beside an untagged vector keeps one rhythm
        macros: this.stretch === 1 ? {} : { '\\arraystretch': String(this.stretch) },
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
