/**
 * The live numbers of a formula, pure and DOM-free: the runtime (formula.ts) and the build's
 * pre-typesetting (scripts/prerender-formulas.mjs, through vite.config.ts) must cut a formula into
 * the same frame, or a pre-typeset formula would never be found again.
 */

/**
 * Every decimal literal (`-1.25`, `0.50`; what `num` writes) not directly after `^` or `_`, and every
 * number a slide marks live with `\live{40}` (an integer that changes with the state: a count), and
 * the TeX around them. Two formulas with the same `frame` differ only in these numbers. Other
 * integers stay in the frame: they are indices and exponents far more often than live values.
 */
export function liveNumbers(tex: string): { frame: string; values: string[] } {
  const values: string[] = [];
  const frame = tex.replace(
    /\\live\{(-?\d+(?:\.\d+)?)\}|(^|[^^_\d.])(-?\d+\.\d+)/g,
    (_m, marked?: string, before?: string, v?: string) => {
      if (marked !== undefined) {
        values.push(marked);
        return '\uE000';
      }
      values.push(v!);
      return `${before}\uE000`;
    },
  );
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
 * The key of a typeset frame: display and inline formulas of the same TeX differ, and so do matrix
 * rows stretched apart (`stretch`, KaTeX's \\arraystretch; 1 is KaTeX's own spacing).
 */
export function frameKey(frame: string, display: boolean, stretch = 1): string {
  return `${stretch === 1 ? '' : `${stretch}|`}${display ? 'D' : 'I'}${frame}`;
}

/** KaTeX's options for every formula of the deck, at run time and at build time alike. */
export const KATEX_OPTIONS = {
  throwOnError: false,
  output: 'html',
  trust: (t: { command: string }): boolean => t.command === '\\htmlData',
  strict: 'ignore',
} as const;
