// Records the formulas each slide's demo shows (all slides, or the ids given as arguments), for the build to typeset (scripts/prerender-formulas.mjs):
// src/slides/<id>/typeset.formulas, what it shows when it opens (fetched with the demo), and
// <id>.more.formulas, what other steps and states show (fetched when the first of them is asked for), and
// <id>.reflow.formulas, the frames of those only the reflowing layout shows (stretched matrix rows; fetched after
// .more, so the projector's steps do not download them). Run after changing a slide's TeX: `npm run formulas` (it builds first).
// Per slide that typesets (budget.mjs's usesKatex), on one browser page:
// - the deck at the default state, then at each reveal step (the deck's own step API);
// - its embed at the default state, then the states the schema allows (every option, both ends and
//   the middle of every range, seeded random states; duplicates visited once), set through the permalink;
// - its embed in a course page's narrow frame, 760 px and 360 px (the reflowing layout: tagged matrices
//   get their rows stretched, other frames), at the default state and, where a frame differs there from
//   the projector layout's, at each reveal step and the same states again.
// A formula this misses still works (the page loads KaTeX for it); slides.spec.ts fails if one is
// missed in the deck at any reveal step of the default state, embed.spec.ts for the matrix slides' narrow embeds.
// --opening: only what each slide shows when it opens (deck and embeds at the default state, no steps,
// no states), keeping the other frames of the files already there: after a layout change that only
// moves opening frames, a few minutes instead of all of them.
import { chromium } from '@playwright/test';
import { existsSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { slideOrder, usesKatex } from './budget.mjs';
import { findChromium } from './ensure-chromium.mjs';
import { serve } from './serve.mjs';

const PORT = Number(process.env.DECK_PORT ?? 4179);
const RANDOM_STATES = 16;

/**
 * A seeded generator (mulberry32), seeded by the slide's place in the lecture: the same states on
 * every run, of all slides or of some, so the files change only with the slides.
 */
function random(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** Query strings of the states to visit: one field varied at a time, then random states. */
function states(spec, rnd) {
  const out = [];
  const pick = (f) => {
    switch (f.kind) {
      case 'bool':
        return rnd() < 0.5 ? '1' : '0';
      case 'enum':
        return encodeURIComponent(f.options[Math.floor(rnd() * f.options.length)]);
      case 'int':
        return String(f.min + Math.floor(rnd() * (f.max - f.min + 1)));
      case 'number':
        return String(f.min + rnd() * (f.max - f.min));
      case 'points':
        return f.default
          .map((p) => p.map(() => (f.min + rnd() * (f.max - f.min)).toFixed(3)).join(','))
          .join(';');
    }
  };
  for (const [key, f] of Object.entries(spec)) {
    const values =
      f.kind === 'bool'
        ? ['0', '1']
        : f.kind === 'enum'
          ? f.options.map(encodeURIComponent)
          : f.kind === 'int'
            ? Array.from({ length: Math.min(f.max - f.min + 1, 25) }, (_, i) => String(f.min + i))
            : f.kind === 'number'
              ? [f.min, (f.min + f.max) / 2, f.max].map(String)
              : [];
    for (const v of values) out.push(`${key}=${v}`);
  }
  for (let i = 0; i < RANDOM_STATES; i++)
    out.push(
      Object.entries(spec)
        .map(([k, f]) => `${k}=${pick(f)}`)
        .join('&'),
    );
  // a state reached twice (a field's default among its values, two equal random picks) is visited once
  return [...new Set(out)];
}

const settle = (page) =>
  page
    .waitForFunction(
      () => !document.querySelector('.formula:empty') && !!window.__deck && window.__deck.slide() !== null,
      null,
      { timeout: 15_000 },
    )
    .then(() => page.waitForTimeout(150))
    // every formula typeset, by the build's files or by KaTeX (a stretched matrix re-typesets late)
    .then(() => page.evaluate(() => window.__deck.typeset()));
const logOf = (page) => page.evaluate(() => window.__deck.formulas());

/**
 * In the page: each reveal step, then each state of `queries` through the permalink (as a pasted
 * link is read); after each, two frames (a slide may rebuild its formulas in its frame) and every
 * formula typeset, so a frame KaTeX had to load for is typeset, and logged, before the next state
 * replaces it.
 */
const walk = (page, id, queries, steps) =>
  page.evaluate(
    async ({ id, queries, steps }) => {
      const d = window.__deck;
      const frames = () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
      for (let s = 1; s <= steps; s++) {
        d.stepTo(s);
        await frames();
        await d.typeset();
      }
      if (steps > 0) d.stepTo(0);
      for (const q of queries) {
        history.replaceState(null, '', `#/${id}?${q}`);
        window.dispatchEvent(new PopStateEvent('popstate'));
        await frames();
        await d.typeset();
      }
    },
    { id, queries, steps },
  );

const server = await serve('dist', PORT);
const browser = await chromium.launch({
  executablePath: findChromium() ?? '/usr/bin/chromium',
  args: [
    '--use-angle=swiftshader',
    '--enable-unsafe-swiftshader',
    '--disable-background-networking',
    '--no-first-run',
  ],
});
/** Entries of a log not seen yet, by frame key, first seen wins (the opening state first). */
const add = (into, log) => {
  for (const f of log)
    if (!into.has(f.key))
      into.set(f.key, f.stretch === 1 ? [f.display, f.tex] : [f.display, f.tex, f.stretch]);
};
/** A slide's file: when it opens (''), other steps and states ('.more'), the reflowed layout's other frames ('.reflow'). */
const file = (id, part = '') => `src/slides/${id}/typeset${part}.formulas`;
const read = (path) => (existsSync(path) ? JSON.parse(readFileSync(path, 'utf8')) : []);
const write = (path, entries) => {
  if (entries.length === 0 && !/\/[a-z0-9-]+\.formulas$/.test(path)) return existsSync(path) && rmSync(path);
  writeFileSync(path, `[\n${entries.map((e) => `  ${JSON.stringify(e)}`).join(',\n')}\n]\n`);
};
/** A course page's frames: the column of a course page, and a phone's. */
const NARROW = [
  { width: 760, height: 430 },
  { width: 360, height: 640 },
];
const WIDE = { width: 1920, height: 1080 };
try {
  const started = Date.now();
  const openingOnly = process.argv.includes('--opening');
  const asked = process.argv.slice(2).filter((a) => !a.startsWith('--'));
  const ids = slideOrder().filter((id) => usesKatex(id) && (asked.length === 0 || asked.includes(id)));
  const page = await browser.newPage({ viewport: WIDE, serviceWorkers: 'block' });
  const open = async (url, size) => {
    await page.setViewportSize(size);
    // a fresh page each time (a link differing only in its hash would be a same-page navigation)
    await page.goto('about:blank');
    await page.goto(url);
    await settle(page);
  };
  for (const id of ids) {
    const opening = new Map();
    const rest = new Map();
    // the deck at its first step, then its reveal steps
    await open(`${server.url}#/${id}`, WIDE);
    add(opening, await logOf(page));
    const steps = await page.evaluate(() => window.__deck.steps());
    const queries = openingOnly
      ? []
      : states(await page.evaluate(() => window.__deck.spec()), random(slideOrder().indexOf(id) + 1));
    if (!openingOnly) {
      await walk(page, id, [], steps);
      add(rest, await logOf(page));
    }
    // an embed, then the states the schema allows
    await open(`${server.url}?embed#/${id}`, WIDE);
    add(opening, await logOf(page));
    const wide = new Set((await logOf(page)).map((f) => f.key));
    if (!openingOnly) {
      await walk(page, id, queries, 0);
      add(rest, await logOf(page));
      for (const f of await logOf(page)) wide.add(f.key);
    }
    // and in a course page's narrow frames: again where the reflowed layout typesets other frames
    for (const size of NARROW) {
      await open(`${server.url}?embed#/${id}`, size);
      const log = await logOf(page);
      add(opening, log);
      if (openingOnly || log.every((f) => wide.has(f.key))) continue;
      await walk(page, id, queries, steps);
      add(rest, await logOf(page));
    }
    if (openingOnly) {
      const at = (e) => `${e[0]}:${e[2] ?? 1}:${e[1]}`;
      const shown = new Set([...opening.values()].map(at));
      for (const e of [...read(file(id)), ...read(file(id, '.more')), ...read(file(id, '.reflow'))])
        if (!shown.has(at(e))) rest.set(`kept:${at(e)}`, e);
    }
    for (const k of opening.keys()) rest.delete(k);
    write(file(id), [...opening.values()]);
    // a stretched frame apart: the projector's steps then do not fetch what only a narrow frame shows
    const stretched = (e) => e.length === 3;
    write(
      file(id, '.more'),
      [...rest.values()].filter((e) => !stretched(e)),
    );
    write(file(id, '.reflow'), [...rest.values()].filter(stretched));
    const narrow = [...rest.values()].filter(stretched).length;
    process.stdout.write(
      `${id}: ${opening.size} frames when it opens, ${rest.size - narrow} more, ${narrow} in the reflowed layout (${queries.length} states, ${steps} steps)\n`,
    );
  }
  process.stdout.write(
    `recorded ${ids.length} slides in ${((Date.now() - started) / 60_000).toFixed(1)} min\n`,
  );
} finally {
  await browser.close();
  try {
    server.stop();
  } catch {
    // the preview server has already gone
  }
}
