import { frameKey, KATEX_OPTIONS, liveNumbers, markedTex, shownNumber } from './live-numbers';
import { typesetDone } from './typeset';
import './formula.css';

export { liveNumbers, markedTex, shownNumber } from './live-numbers';

type Katex = typeof import('katex').default;

/** A formula the build typeset (scripts/prerender-formulas.mjs): its HTML and the numbers it shows. */
interface Typeset {
  html: string;
  values: readonly string[];
}
/** `[key, html, values]`, what a slide's `typeset/<id>.formulas` module exports. */
export type TypesetEntry = readonly [string, string, readonly string[]];

const typeset = new Map<string, Typeset>();
/** Every formula typeset on this page, prerendered or not, by frame key: `npm run formulas` records them. */
const shown = new Map<string, { tex: string; display: boolean; stretch: number; prerendered: boolean }>();

let katex: Katex | null = null;
let cssReady = false;
const waiting = new Set<Formula>();
let loadingCss: Promise<void> | null = null;
let loadingKatex: Promise<void> | null = null;
let inFlight: Promise<void> | null = null;

/**
 * Where the rest of a slide's typeset formulas are, not fetched yet: its other steps and states
 * (`.more`), and the frames only the reflowing layout typesets there (`.reflow`: stretched matrix rows).
 */
const more: { load: () => Promise<unknown>; stretched: boolean }[] = [];

/**
 * Formulas a slide's demo will show, typeset at build time: registered when its demo is fetched,
 * with the ways to the rest of them, fetched when a formula is not among these: `rest` for a frame
 * of the projector's layout, `reflowRest` for a stretched one (a phone or a narrow frame).
 */
export function addTypeset(
  entries: readonly TypesetEntry[],
  rest?: () => Promise<unknown>,
  reflowRest?: () => Promise<unknown>,
): void {
  for (const [key, html, values] of entries) if (!typeset.has(key)) typeset.set(key, { html, values });
  if (rest) more.push({ load: rest, stretched: false });
  if (reflowRest) more.push({ load: reflowRest, stretched: true });
}

/** What this page typeset, for the recorder and the tests: each frame once, and whether it came prerendered. */
export function typesetLog(): {
  key: string;
  tex: string;
  display: boolean;
  stretch: number;
  prerendered: boolean;
}[] {
  return [...shown].map(([key, f]) => ({ key, ...f }));
}

function flush(): void {
  const now = [...waiting];
  waiting.clear();
  for (const f of now) f.render();
  typesetDone();
}

/** Wait for `load`, then typeset whatever waits; katexReady() waits for every such load. */
function track(load: Promise<void>, orElse?: () => void): void {
  const done = load.then(flush, (err: unknown) =>
    orElse ? orElse() : console.error('KaTeX could not be loaded', err),
  );
  const before = inFlight;
  const all: Promise<void> = (before ? Promise.all([before, done]).then(() => undefined) : done).finally(
    () => {
      if (inFlight === all) inFlight = null;
    },
  );
  inFlight = all;
}

/**
 * The stylesheet alone is enough for a formula the build typeset; KaTeX itself (a third of the
 * deck's script) loads only for a formula it did not, on first use.
 */
function needCss(): void {
  loadingCss ??= import('katex/dist/katex.min.css').then(() => {
    cssReady = true;
  });
  track(loadingCss);
}
let moreLoading = 0;
/**
 * Fetch the rest of every registered slide's typeset formulas, first the kind the missing frame is
 * (stretched or not: a narrow embed's product steps need not fetch the projector's), then any other
 * left; false if there is none left to fetch or on its way (then only KaTeX can typeset it).
 */
function needMore(stretched: boolean): boolean {
  if (more.length === 0) return moreLoading > 0;
  const kind = more.filter((m) => m.stretched === stretched);
  const now = kind.length > 0 ? kind : more.slice();
  for (const m of now) more.splice(more.indexOf(m), 1);
  moreLoading++;
  const load = Promise.all(now.map((m) => m.load())).finally(() => moreLoading--);
  // if that fails (offline, a new build), what waits is typeset by KaTeX instead
  track(
    load.then(() => undefined),
    flush,
  );
  return true;
}
function needKatex(): void {
  loadingKatex ??= Promise.all([import('katex'), import('katex/dist/katex.min.css')]).then(([m]) => {
    katex = m.default;
    cssReady = true;
  });
  track(loadingKatex);
}

/** Resolves once every formula built so far is typeset (print and the overview wait for it). */
export function katexReady(): Promise<void> {
  return inFlight ? inFlight.then(() => katexReady()) : Promise.resolve();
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
  // The reflowing layout is a class on the root (deck/layout/reflow.ts); its CSS sizes the entries.
  layoutWatch ??= new MutationObserver(() => {
    for (const g of entryFormulas) {
      if (g.el.isConnected) g.refit();
      else entryFormulas.delete(g);
    }
  });
  layoutWatch.observe(document.documentElement, { attributes: true, attributeFilter: ['class'] });
}

/**
 * A formula typeset by KaTeX into the DOM, or inserted as the build typeset it (KaTeX's own HTML,
 * with the numbers it was typeset with rewritten; the CSP allows its inline styles), and kept current cheaply: when only its numbers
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
    if (this.frame !== null) {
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

  /** Typeset the current TeX: as the build typeset it, else by KaTeX (called again when either arrives). */
  render(): void {
    const { frame, values } = liveNumbers(this.tex);
    const key = frameKey(frame, this.display, this.stretch);
    const pre = typeset.get(key);
    if (!(pre ? cssReady : katex)) {
      if (!this.el.firstChild) this.el.textContent = ' ';
      waiting.add(this);
      if (pre) needCss();
      else if (!needMore(this.stretch !== 1)) needKatex();
      return;
    }
    if (!shown.has(key))
      shown.set(key, { tex: this.tex, display: this.display, stretch: this.stretch, prerendered: !!pre });
    this.typeset(pre, frame, values, key);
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
    this.frame = null;
    this.render();
    typesetDone(); // the page below the formula moved
  }

  private typeset(pre: Typeset | undefined, frame: string, values: string[], key: string): void {
    this.frame = null;
    try {
      if (pre) this.el.innerHTML = pre.html;
      else
        katex!.render(markedTex(frame, values), this.el, {
          displayMode: this.display,
          ...KATEX_OPTIONS,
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
        // A prerendered frame shows the numbers it was typeset with: write in today's.
        if (pre)
          for (let i = 0; i < values.length; i++)
            if (values[i] !== pre.values[i]) slots[i]!.textContent = shownNumber(values[i]!);
      } else if (pre && values.some((v, i) => v !== pre.values[i])) {
        // numbers that cannot be rewritten in place: only KaTeX can show this state
        typeset.delete(key);
        this.render();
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
