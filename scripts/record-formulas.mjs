// Records the formulas each slide's demo shows (all slides, or the ids given as arguments), for the build to typeset (scripts/prerender-formulas.mjs):
// src/slides/typeset/<id>.formulas, what it shows when it opens (fetched with the demo), and
// <id>.more.formulas, what other steps and states show (fetched when the first of them is asked for). Run after changing a slide's TeX: `npm run formulas` (it builds first).
// Per slide that typesets (budget.mjs's usesKatex): its embed at the default state (also in a 760 px
// frame, where matrices' rows are stretched), the deck at each
// reveal step, then states the schema allows (every option, both ends and the middle of every range,
// seeded random states) set through the permalink.
// A formula this misses still works (the page loads KaTeX for it); the budget test says so at default state.
import { chromium } from '@playwright/test';
import { existsSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { slideOrder, usesKatex } from './budget.mjs';
import { findChromium } from './ensure-chromium.mjs';
import { serve } from './serve.mjs';

const PORT = Number(process.env.DECK_PORT ?? 4179);
const RANDOM_STATES = 16;

/** A seeded generator (mulberry32): the same states on every run, so the files change only with the slides. */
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
        return f.default.map((p) => p.map(() => (f.min + rnd() * (f.max - f.min)).toFixed(3)).join(',')).join(';');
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
  for (let i = 0; i < RANDOM_STATES; i++) out.push(Object.entries(spec).map(([k, f]) => `${k}=${pick(f)}`).join('&'));
  return out;
}

const settle = (page) =>
  page
    .waitForFunction(() => !document.querySelector('.formula:empty') && !!window.__deck && window.__deck.slide() !== null, null, { timeout: 15_000 })
    .then(() => page.waitForTimeout(150))
    // every formula typeset, by the build's files or by KaTeX (a stretched matrix re-typesets late)
    .then(() => page.evaluate(() => window.__deck.typeset()));
const logOf = (page) => page.evaluate(() => window.__deck.formulas());

const server = await serve('dist', PORT);
const browser = await chromium.launch({ executablePath: findChromium() ?? '/usr/bin/chromium', args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking', '--no-first-run'] });
/** Entries of a log not seen yet, by frame key, first seen wins (the opening state first). */
const add = (into, log) => {
  for (const f of log) if (!into.has(f.key)) into.set(f.key, f.stretch === 1 ? [f.display, f.tex] : [f.display, f.tex, f.stretch]);
};
const file = (id, more = false) => `src/slides/typeset/${id}${more ? '.more' : ''}.formulas`;
const read = (path) => (existsSync(path) ? JSON.parse(readFileSync(path, 'utf8')) : []);
const write = (path, entries) => {
  if (entries.length === 0 && path.endsWith('.more.formulas')) return existsSync(path) && rmSync(path);
  writeFileSync(path, `[\n${entries.map((e) => `  ${JSON.stringify(e)}`).join(',\n')}\n]\n`);
};
try {
  // --opening: record only what each slide shows when it opens, and split the files already there by it
  const openingOnly = process.argv.includes('--opening');
  const asked = process.argv.slice(2).filter((a) => !a.startsWith('--'));
  const ids = slideOrder().filter((id) => usesKatex(id) && (asked.length === 0 || asked.includes(id)));
  const page = await browser.newPage({ viewport: { width: 1920, height: 1080 }, serviceWorkers: 'block' });
  for (const id of ids) {
    // what the slide shows when it opens: in an embed, and in the deck at its first step
    const opening = new Map();
    await page.goto(`${server.url}?embed#/${id}`);
    await settle(page);
    add(opening, await logOf(page));
    await page.goto(`${server.url}#/${id}`);
    await settle(page);
    add(opening, await logOf(page));
    // and in a course page's narrow frame (reflowed: tagged matrices get their rows stretched)
    await page.setViewportSize({ width: 760, height: 430 });
    await page.goto(`${server.url}?embed#/${id}`);
    await settle(page);
    add(opening, await logOf(page));
    await page.setViewportSize({ width: 1920, height: 1080 });
    const rest = new Map();
    if (openingOnly) {
      const shown = new Set([...opening.values()].map((e) => e[1]));
      for (const e of [...read(file(id)), ...read(file(id, true))]) if (!shown.has(e[1])) rest.set(`tex:${e[1]}`, e);
    } else {
      // the deck, stepping through the slide's reveal steps
      for (let i = 0; i < 6; i++) {
        await page.keyboard.press('ArrowRight');
        await page.waitForTimeout(200);
        if ((await page.evaluate(() => window.__deck.slide())) !== id) break;
      }
      add(rest, await logOf(page));
      await page.goto(`${server.url}?embed#/${id}`);
      await settle(page);
      const spec = await page.evaluate(() => window.__deck.spec());
      for (const q of states(spec, random(ids.indexOf(id) + 1))) {
        await page.evaluate((h) => (location.hash = h), `#/${id}?${q}`);
        await page.waitForTimeout(60);
      }
      await settle(page);
      add(rest, await logOf(page));
      for (const k of opening.keys()) rest.delete(k);
    }
    write(file(id), [...opening.values()]);
    write(file(id, true), [...rest.values()]);
    process.stdout.write(`${id}: ${opening.size} frames when it opens, ${rest.size} more\n`);
  }
} finally {
  await browser.close();
  try {
    server.stop();
  } catch {
    // the preview server has already gone
  }
}
