import { readFileSync } from 'node:fs';
import { expect, test } from '@playwright/test';
// @ts-expect-error: a plain .mjs script without declarations
import { DECK_BUDGET, EMBED_BUDGET, measure } from '../../scripts/budget.mjs';

/**
 * The download budget, read off the built dist/ (no page load): JS + CSS gzipped. An embed's
 * figure "in all" is what it fetches when it opens plus the formulas its other steps and states
 * fetch later (`<id>.more.formulas`). A slide that typesets formulas counts KaTeX's stylesheet and
 * the formulas the build typeset for it; KaTeX's script only if the build typeset none
 * (slides.spec.ts checks that a slide's default state needs no KaTeX). Figures and what they leave
 * out: BENCHMARKS.md.
 */
interface Measured {
  deck: number;
  entryFiles: string[];
  slides: { id: string; open: number; all: number; katex: false | 'css' | 'js' }[];
}

test('budget: the deck’s first view and every one-slide embed, opened and in all, stay within their download budgets', () => {
  const r = measure('dist') as Measured;
  const kib = (b: number): string => `${(b / 1024).toFixed(1)} KiB`;
  expect(r.deck, `deck first view ${kib(r.deck)}`).toBeLessThanOrEqual(DECK_BUDGET);
  expect(r.slides.length).toBeGreaterThan(40);
  const past = (k: 'open' | 'all'): string[] =>
    r.slides.filter((s) => s[k] > EMBED_BUDGET).map((s) => `${s.id} ${kib(s[k])}`);
  expect(past('open'), `embeds past ${kib(EMBED_BUDGET)} when they open`).toEqual([]);
  expect(past('all'), `embeds past ${kib(EMBED_BUDGET)} in all (with their .more formulas)`).toEqual([]);
  for (const s of r.slides) expect(s.all, s.id).toBeGreaterThanOrEqual(s.open);
  // every slide with formulas has them typeset at build time: none downloads KaTeX's script to open
  expect(
    r.slides.filter((s) => s.katex === 'js').map((s) => s.id),
    'slides without src/slides/<id>/typeset.formulas',
  ).toEqual([]);
  // an embed runs without reveal.js: neither its script (a config key only reveal has) nor its
  // stylesheet (its arrows) is in what every page loads
  const entry = r.entryFiles.map((f) => readFileSync(`dist/${f}`, 'utf8')).join('\n');
  expect(entry.includes('autoSlideStoppable'), 'reveal.js in the entry').toBe(false);
  expect(entry.includes('navigate-left'), 'reveal.css in the entry').toBe(false);
});
