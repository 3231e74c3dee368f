import type { Plugin } from 'vite';

/** Formulas typeset at build time: each src/slides/typeset/<id>.formulas becomes a module of KaTeX's HTML. */
export function prerenderFormulas(cut: {
  liveNumbers: (tex: string) => { frame: string; values: string[] };
  markedTex: (frame: string, values: readonly string[]) => string;
  frameKey: (frame: string, display: boolean, stretch?: number) => string;
  options: object;
}): Plugin;

/** The module text of one `.formulas` file (exported for its unit test). */
export function moduleFor(
  text: string,
  id: string,
  cut: Parameters<typeof prerenderFormulas>[0],
  formula: string,
  more?: string | null,
  reflow?: string | null,
): string;

/** The files an opening `<id>.formulas` points at: `.more.formulas` (projector frames), `.reflow.formulas` (stretched ones), null where missing. */
export function restOf(
  id: string,
  exists?: (path: string) => boolean,
): { more: string | null; reflow: string | null };
