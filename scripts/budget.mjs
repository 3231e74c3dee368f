// The download budget, read off a build: what an embed of one slide and the full deck's first view
// fetch, JS + CSS, gzipped (zlib level 6, what web servers commonly send), from dist/.vite/manifest.json.
// An embed's figure "in all" is what it fetches when it opens plus what it can fetch later: the
// formulas its other steps and states show (src/slides/<id>/typeset.more.formulas, fetched the first
// time one is not in the opening file, and <id>.reflow.formulas, the reflowed layout's, after it). A 3-D
// slide's figures include three's OrbitControls, fetched when its panel is built. KaTeX's CSS counts where a slide typesets formulas, with the
// slide's formulas typeset at build time (src/slides/<id>/typeset.formulas,
// scripts/prerender-formulas.mjs); KaTeX's JS only where a slide has no such file: at its default
// state the page then needs no KaTeX (tests/browser/slides.spec.ts checks that the build typeset
// every formula a slide shows there). An embed runs without reveal.js (src/deck/embed/one-slide.ts); the
// deck fetches reveal.js and its stylesheet at once, as a chunk (src/deck/present/reveal-runtime.ts), which
// its first view counts. Fonts and images are not counted (the browser fetches a KaTeX font only
// for glyphs on screen).
// Run: npx vite build && node scripts/budget.mjs
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';

export const EMBED_BUDGET = 280 * 1024;
export const DECK_BUDGET = 264 * 1024;

/** The slide ids in lecture order, from the registry's ORDER. */
export function slideOrder(root = '.') {
  const src = readFileSync(join(root, 'src/slides/index.ts'), 'utf8');
  const order = src.slice(src.indexOf('ORDER = ['), src.indexOf('] as const'));
  return [...order.matchAll(/'([a-z0-9-]+)'/g)].map((m) => m[1]);
}

/**
 * Whether a slide's demo typesets formulas: its source imports reach src/scene/formula/formula.ts, which
 * fetches KaTeX (JS and CSS, one dynamic chunk each) when the first formula is built.
 */
export function usesKatex(id, root = '.') {
  const seen = new Set();
  const todo = [resolve(root, `src/slides/${id}/mount.ts`)];
  while (todo.length) {
    const file = todo.pop();
    if (seen.has(file)) continue;
    seen.add(file);
    if (file.endsWith('/src/scene/formula.ts')) return true;
    for (const m of readFileSync(file, 'utf8').matchAll(
      /^import\s+(?!type\b)[^'"]*?['"](\.{1,2}\/[^'"]+)['"]/gm,
    )) {
      const base = resolve(dirname(file), m[1]);
      const next = [`${base}.ts`, base].find((f) => f.endsWith('.ts') && existsSync(f));
      if (next) todo.push(next);
    }
  }
  return false;
}

/** Whether a slide's demo builds a 3-D panel (orbited: it fetches three's OrbitControls when it opens). */
export function orbits(id, root = '.') {
  return /kind:\s*'3d'/.test(readFileSync(join(root, `src/slides/${id}/mount.ts`), 'utf8'));
}

/**
 * Whether a slide that typesets shows any formula: its recorded files list one. A slide that imports
 * the formula module only for `num()` (curves-summary, arc-length-table) builds no formula, so it
 * fetches neither KaTeX nor its stylesheet (slides.spec.ts checks that in the browser).
 */
export function showsFormulas(id, root = '.') {
  const file = join(root, `src/slides/${id}/typeset.formulas`);
  if (!existsSync(file)) return true;
  return (
    JSON.parse(readFileSync(file, 'utf8')).length > 0 ||
    existsSync(join(root, `src/slides/${id}/typeset.more.formulas`))
  );
}

/** Sizes of what each slide's embed and the deck's first view download. */
export function measure(dist = 'dist', root = '.') {
  const manifest = JSON.parse(readFileSync(join(dist, '.vite/manifest.json'), 'utf8'));
  const gz = new Map();
  const size = (file) => {
    if (!gz.has(file)) gz.set(file, gzipSync(readFileSync(join(dist, file))).length);
    return gz.get(file);
  };
  /** Every file a manifest entry loads with it: its chunk, its styles, its static imports' (not dynamic ones). */
  const closure = (key, files = new Set()) => {
    const e = manifest[key];
    if (!e) throw new Error(`budget: no manifest entry ${key}`);
    if (files.has(e.file)) return files;
    files.add(e.file);
    for (const c of e.css ?? []) files.add(c);
    for (const i of e.imports ?? []) closure(i, files);
    return files;
  };
  const total = (files) => [...files].reduce((s, f) => s + size(f), 0);
  const entry = closure('index.html');
  const katexKey = Object.keys(manifest).find((k) => /node_modules\/katex\/dist\/katex\.m?js$/.test(k));
  const katexCss = Object.keys(manifest).find((k) =>
    /node_modules\/katex\/dist\/katex(\.min)?\.css$/.test(k),
  );
  const withKatex = (files, js = true) => {
    if (katexKey && js) closure(katexKey, files);
    if (katexCss) files.add(manifest[katexCss].file);
    return files;
  };
  const typeset = (id) => `src/slides/${id}/typeset.formulas`;
  const more = (id) => `src/slides/${id}/typeset.more.formulas`;
  // only the reflowing layout (a phone, a narrow course frame) fetches it, after .more (prerender-formulas.mjs)
  const reflow = (id) => `src/slides/${id}/typeset.reflow.formulas`;
  // three's OrbitControls, a chunk of its own that a 3-D panel fetches when it is built (scene/panel/orbit.ts)
  const orbitKey = Object.keys(manifest).find((k) => /OrbitControls\.js$/.test(k));
  const demo = (id, files) => {
    closure(`src/slides/${id}/mount.ts`, files);
    if (orbitKey && orbits(id, root)) closure(orbitKey, files);
    if (!usesKatex(id, root)) return files;
    if (!manifest[typeset(id)]) return withKatex(files);
    closure(typeset(id), files);
    return showsFormulas(id, root) ? withKatex(files, false) : files;
  };
  const katexOf = (id) =>
    !usesKatex(id, root) ? false : !manifest[typeset(id)] ? 'js' : showsFormulas(id, root) ? 'css' : false;
  const slides = slideOrder(root).map((id) => {
    const opening = demo(id, new Set(entry));
    const later = new Set(opening);
    if (usesKatex(id, root)) for (const f of [more(id), reflow(id)]) if (manifest[f]) closure(f, later);
    return {
      id,
      /** what the embed fetches when it opens */
      open: total(opening),
      /** and with what its steps and states can fetch later (its .more formulas) */
      all: total(later),
      katex: katexOf(id),
    };
  });
  // the deck opens on the title, fetches reveal.js (its own chunk, at once) and its neighbour's demo
  // ahead (a fetched demo builds no formula yet)
  const [first, second] = slideOrder(root);
  const deckFiles = closure(`src/slides/${second}/mount.ts`, demo(first, new Set(entry)));
  if (manifest['src/deck/present/reveal-runtime.ts'])
    closure('src/deck/present/reveal-runtime.ts', deckFiles);
  const katex = katexKey ? total(withKatex(new Set())) : 0;
  return { entry: total(entry), entryFiles: [...entry], deck: total(deckFiles), katex, slides };
}

if (import.meta.url === `file://${process.argv[1]}`) {
  const r = measure();
  const kib = (b) => `${(b / 1024).toFixed(1)} KiB`;
  console.log(`entry (index.html and its imports): ${kib(r.entry)}; KaTeX JS + CSS: ${kib(r.katex)}`);
  console.log(
    `deck, first view (title + reveal.js + keyframing prefetched): ${kib(r.deck)} of ${kib(DECK_BUDGET)}`,
  );
  const by = (k) => [...r.slides].sort((a, b) => b[k] - a[k]);
  for (const [k, what] of [
    ['open', 'when it opens'],
    ['all', 'in all'],
  ])
    console.log(
      `embeds ${what}: largest ${by(k)[0].id} ${kib(by(k)[0][k])}, smallest ${by(k).at(-1).id} ${kib(by(k).at(-1)[k])}, budget ${kib(EMBED_BUDGET)}`,
    );
  const note = { js: '  (KaTeX)', css: '  (KaTeX CSS, formulas typeset at build time)' };
  console.log(`  ${'slide'.padEnd(30)} ${'opens'.padStart(10)} ${'in all'.padStart(10)}`);
  for (const s of r.slides)
    console.log(
      `  ${s.id.padEnd(30)} ${kib(s.open).padStart(10)} ${kib(s.all).padStart(10)}${s.katex ? note[s.katex] : ''}`,
    );
}
