import { readdirSync, readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { moduleFor, nextFile } from '../../scripts/prerender-formulas.mjs';
import { frameKey, KATEX_OPTIONS, liveNumbers, markedTex } from '../../src/scene/live-numbers';
import { ORDER } from '../../src/slides/index';

const cut = { liveNumbers, markedTex, frameKey, options: KATEX_OPTIONS };
const dir = 'src/slides/typeset';
const files = readdirSync(dir).filter((f) => f.endsWith('.formulas'));

/** The entries a `.formulas` module registers: `addTypeset([...])` parsed back. */
function entries(file: string): [string, string, string[]][] {
  const code = moduleFor(readFileSync(`${dir}/${file}`, 'utf8'), file, cut, '/formula.ts');
  return JSON.parse(code.slice(code.indexOf('addTypeset(') + 'addTypeset('.length, code.lastIndexOf(')'))) as [string, string, string[]][];
}

describe('the formulas typeset at build time (src/slides/typeset)', () => {
  it('belong to slides that exist', () => {
    expect(files.length).toBeGreaterThan(20);
    for (const f of files) expect(ORDER as readonly string[], f).toContain(f.replace(/(\.more|\.reflow)?\.formulas$/, ''));
  });

  it.each(files)('%s: every formula typesets without an error, each live number in a marked group', (file) => {
    for (const [key, html, values] of entries(file)) {
      expect(html, key).not.toContain('katex-error');
      const marks = new Set([...html.matchAll(/data-kv="(\d+)"/g)].map((m) => Number(m[1])));
      expect(marks.size, key).toBe(values.length);
    }
  });

  it('keys a frame as the runtime does, so a state with other numbers finds it', () => {
    const [key, , values] = entries(files[0]!)[0]!;
    const d = key.startsWith('D');
    let i = 0;
    const other = key.slice(1).replace(/\uE000/g, () => (values[i++]!.includes('.') ? '9.99' : '\\live{7}'));
    expect(frameKey(liveNumbers(other).frame, d)).toBe(key);
  });

  it('points the opening file at the rest of a slide\'s formulas, and the rest at nothing further', () => {
    const text = '[[true, "a = 1.25"]]';
    expect(moduleFor(text, 'a.formulas', cut, '/f.ts', '/x/a.more.formulas')).toContain(', () => import("/x/a.more.formulas"));');
    expect(moduleFor(text, 'a.more.formulas', cut, '/f.ts')).toMatch(/\]\]\);\n$/);
  });

  it('chains a slide\'s files: opening, then other steps and states, then the reflowed layout\'s, skipping a missing one', () => {
    const all = (): boolean => true;
    expect(nextFile('/x/b.formulas', all)).toBe('/x/b.more.formulas');
    expect(nextFile('/x/b.more.formulas', all)).toBe('/x/b.reflow.formulas');
    expect(nextFile('/x/b.reflow.formulas', all)).toBeNull();
    expect(nextFile('/x/b.formulas', (f: string) => f.endsWith('.reflow.formulas'))).toBe('/x/b.reflow.formulas');
    expect(nextFile('/x/b.formulas', () => false)).toBeNull();
    // the committed files: the reflowed layout's frames only where the projector's steps do not show them
    for (const f of files.filter((f) => f.endsWith('.reflow.formulas'))) {
      expect(entries(f).every(([key]) => /^[\d.]+\|/.test(key)), f).toBe(true);
    }
  });

  it('typesets a stretched entry with KaTeX\'s \\arraystretch, under its own key', () => {
    const text = '[[true, "\\\\begin{bmatrix}1 \\\\\\\\ 2\\\\end{bmatrix}"], [true, "\\\\begin{bmatrix}1 \\\\\\\\ 2\\\\end{bmatrix}", 1.5]]';
    const code = moduleFor(text, 's.formulas', cut, '/f.ts');
    const list = JSON.parse(code.slice(code.indexOf('addTypeset(') + 11, code.lastIndexOf(')'))) as [string, string][];
    expect(list.map(([k]) => k.split('|')[0])).toEqual(['D\\begin{bmatrix}1 \\\\ 2\\end{bmatrix}', '1.5']);
    expect(list[0]![1]).not.toBe(list[1]![1]);
  });

  it('rejects a file that is not a list of [display, tex] pairs, naming it', () => {
    expect(() => moduleFor('{"a":1}', 'x.formulas', cut, '/f.ts')).toThrow(/x\.formulas: expected a JSON array/);
    expect(() => moduleFor('[', 'y.formulas', cut, '/f.ts')).toThrow(/y\.formulas: not JSON/);
  });
});
