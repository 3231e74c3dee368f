// Formulas typeset at build time. src/slides/<id>/typeset.formulas lists, as JSON, the formulas a
// slide's demo shows (`[display, tex]` pairs, recorded from the running deck by
// `npm run formulas`; <id>.more.formulas, what other steps and states show; <id>.reflow.formulas, what
// only the reflowing layout shows there); this plugin turns each file into a module that hands KaTeX's HTML of every
// formula's frame to src/scene/formula/formula.ts. A slide whose formulas are all listed then needs only
// KaTeX's stylesheet at run time, not KaTeX (a third of the deck's script); any formula not listed
// still loads KaTeX and is typeset as before. The frame cutting (liveNumbers, markedTex) comes in
// from src/scene/formula/live-numbers.ts through vite.config.ts, so the build and the runtime cut alike.
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import katex from 'katex';

/**
 * @param {{ liveNumbers: (tex: string) => { frame: string; values: string[] };
 *   markedTex: (frame: string, values: readonly string[]) => string;
 *   frameKey: (frame: string, display: boolean) => string; options: object }} cut
 */
export function prerenderFormulas(cut) {
  const formula = resolve('src/scene/formula/formula.ts');
  return {
    name: 'keyframing:prerender-formulas',
    enforce: 'pre',
    load(id) {
      if (!id.endsWith('.formulas')) return null;
      this.addWatchFile(id);
      const rest = restOf(id);
      return moduleFor(readFileSync(id, 'utf8'), id, cut, formula, rest.more, rest.reflow);
    },
  };
}

/**
 * The files `<id>.formulas` (what the slide shows when it opens) points at, each fetched only when a
 * formula is not among those already typeset: `<id>.more.formulas` (its other steps and states) for a
 * frame of the projector's layout, `<id>.reflow.formulas` for a stretched one (matrix rows in a phone's
 * or a course page's narrow frame), so neither layout fetches the other's frames; a file not there is
 * null, and the rest files point at nothing further.
 */
export function restOf(id, exists = existsSync) {
  if (/\.(more|reflow)\.formulas$/.test(id)) return { more: null, reflow: null };
  const base = id.replace(/\.formulas$/, '');
  const at = (f) => (exists(f) ? f : null);
  return { more: at(`${base}.more.formulas`), reflow: at(`${base}.reflow.formulas`) };
}

/**
 * The module of one `.formulas` file: `addTypeset([[key, html, values], …], more)`, each frame once;
 * `more`, the slide's `.more.formulas` (its other steps and states), is fetched only when a formula
 * is not among these.
 */
export function moduleFor(text, id, cut, formula, more = null, reflow = null) {
  let list;
  try {
    list = JSON.parse(text);
  } catch (err) {
    throw new Error(`${id}: not JSON (${err.message})`, { cause: err });
  }
  const ok = (e) =>
    Array.isArray(e) &&
    (e.length === 2 || (e.length === 3 && typeof e[2] === 'number' && e[2] > 0)) &&
    typeof e[0] === 'boolean' &&
    typeof e[1] === 'string';
  if (!Array.isArray(list) || !list.every(ok))
    throw new Error(
      `${id}: expected a JSON array of [display (boolean), tex (string), stretch (number, optional)] entries`,
    );
  const entries = new Map();
  for (const [display, tex, stretch = 1] of list) {
    const { frame, values } = cut.liveNumbers(tex);
    const key = cut.frameKey(frame, display, stretch);
    if (entries.has(key)) continue;
    // matrix rows stretched as the reflowing layout asks (scene/formula/formula.ts, rowStretch)
    const macros = stretch === 1 ? {} : { '\\arraystretch': String(stretch) };
    const html = katex.renderToString(cut.markedTex(frame, values), {
      ...cut.options,
      displayMode: display,
      macros,
    });
    entries.set(key, [key, html, values]);
  }
  const load = (f) => (f ? `() => import(${JSON.stringify(f)})` : 'undefined');
  const rest = more || reflow ? `, ${load(more)}${reflow ? `, ${load(reflow)}` : ''}` : '';
  return `import { addTypeset } from ${JSON.stringify(formula)};\naddTypeset(${JSON.stringify([...entries.values()])}${rest});\n`;
}
