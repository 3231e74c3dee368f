import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { moduleFor, restOf } from '../../scripts/prerender-formulas.mjs';
import { frameKey, KATEX_OPTIONS, liveNumbers, markedTex } from '../../src/scene/formula/live-numbers';
import { ORDER } from '../../src/slides/index';

const cut = { liveNumbers, markedTex, frameKey, options: KATEX_OPTIONS };
/** Every slide folder's typeset files, as `<id>/typeset(.more|.reflow)?.formulas`. */
const files = readdirSync('src/slides', { recursive: true })
  .map(String)
  .filter((f) => /^[a-z0-9-]+\/typeset(\.more|\.reflow)?\.formulas$/.test(f));

/** The entries a `.formulas` module registers: `addTypeset([...])` parsed back. */
function entries(file: string): [string, string, string[]][] {
  const code = moduleFor(readFileSync(`src/slides/${file}`, 'utf8'), file, cut, '/formula.ts');
  return JSON.parse(
    code.slice(code.indexOf('addTypeset(') + 'addTypeset('.length, code.lastIndexOf(')')),
  ) as [string, string, string[]][];
}

describe('the formulas typeset at build time (src/slides/<id>/typeset*.formulas)', () => {
  it('belong to slides that exist', () => {
    expect(files.length).toBeGreaterThan(20);
    for (const f of files) expect(ORDER as readonly string[], f).toContain(f.split('/')[0]);
  });

  it.each(files)(
    '%s: every formula typesets without an error, each live number in a marked group',
    (file) => {
      for (const [key, html, values] of entries(file)) {
        expect(html, key).not.toContain('katex-error');
        const marks = new Set([...html.matchAll(/data-kv="(\d+)"/g)].map((m) => Number(m[1])));
        expect(marks.size, key).toBe(values.length);
      }
    },
  );

  it('keys a frame as the runtime does, so a state with other numbers finds it', () => {
    const [key, , values] = entries(files[0]!)[0]!;
    const d = key.startsWith('D');
    let i = 0;
    const other = key.slice(1).replace(/\uE000/g, () => (values[i++]!.includes('.') ? '9.99' : '\\live{7}'));
    expect(frameKey(liveNumbers(other).frame, d)).toBe(key);
  });

  it("points the opening file at the rest of a slide's formulas, and the rest at nothing further", () => {
    const text = '[[true, "a = 1.25"]]';
    expect(moduleFor(text, 'a.formulas', cut, '/f.ts', '/x/a.more.formulas')).toContain(
      ', () => import("/x/a.more.formulas"));',
    );
    expect(moduleFor(text, 'a.more.formulas', cut, '/f.ts')).toMatch(/\]\]\);\n$/);
  });

  it("points a slide's opening file at its other steps' file and at its reflowed layout's, each fetched for its own kind of frame", () => {
    const all = (): boolean => true;
    expect(restOf('/x/b.formulas', all)).toEqual({
      more: '/x/b.more.formulas',
      reflow: '/x/b.reflow.formulas',
    });
    expect(restOf('/x/b.more.formulas', all)).toEqual({ more: null, reflow: null });
    expect(restOf('/x/b.reflow.formulas', all)).toEqual({ more: null, reflow: null });
    expect(restOf('/x/b.formulas', (f: string) => f.endsWith('.reflow.formulas'))).toEqual({
      more: null,
      reflow: '/x/b.reflow.formulas',
    });
    expect(restOf('/x/b.formulas', () => false)).toEqual({ more: null, reflow: null });
    const text = '[[true, "a = 1.25"]]';
    expect(moduleFor(text, 'a.formulas', cut, '/f.ts', null, '/x/a.reflow.formulas')).toContain(
      ', undefined, () => import("/x/a.reflow.formulas"));',
    );
    expect(
      moduleFor(text, 'a.formulas', cut, '/f.ts', '/x/a.more.formulas', '/x/a.reflow.formulas'),
    ).toContain(', () => import("/x/a.more.formulas"), () => import("/x/a.reflow.formulas"));');
    // the committed files: the reflowed layout's frames are all stretched, the other steps' none
    for (const f of files.filter((f) => f.endsWith('.reflow.formulas')))
      expect(
        entries(f).every(([key]) => /^[\d.]+\|/.test(key)),
        f,
      ).toBe(true);
    for (const f of files.filter((f) => f.endsWith('.more.formulas')))
      expect(
        entries(f).some(([key]) => /^[\d.]+\|/.test(key)),
        f,
      ).toBe(false);
  });

  it("typesets a stretched entry with KaTeX's \\arraystretch, under its own key", () => {
    const text =
      '[[true, "\\\\begin{bmatrix}1 \\\\\\\\ 2\\\\end{bmatrix}"], [true, "\\\\begin{bmatrix}1 \\\\\\\\ 2\\\\end{bmatrix}", 1.5]]';
    const code = moduleFor(text, 's.formulas', cut, '/f.ts');
    const list = JSON.parse(code.slice(code.indexOf('addTypeset(') + 11, code.lastIndexOf(')'))) as [
      string,
      string,
    ][];
    expect(list.map(([k]) => k.split('|')[0])).toEqual(['D\\begin{bmatrix}1 \\\\ 2\\end{bmatrix}', '1.5']);
    expect(list[0]![1]).not.toBe(list[1]![1]);
  });

  it('rejects a file that is not a list of [display, tex] pairs, naming it', () => {
    expect(() => moduleFor('{"a":1}', 'x.formulas', cut, '/f.ts')).toThrow(
      /x\.formulas: expected a JSON array/,
    );
    expect(() => moduleFor('[', 'y.formulas', cut, '/f.ts')).toThrow(/y\.formulas: not JSON/);
  });
});
