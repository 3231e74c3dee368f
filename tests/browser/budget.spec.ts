import { expect, test } from '@playwright/test';
// @ts-expect-error: a plain .mjs script without declarations
import { DECK_BUDGET, EMBED_BUDGET, measure } from '../../scripts/budget.mjs';

/**
 * The download budget, read off the built dist/ (no page load): JS + CSS gzipped. A slide that
 * typesets formulas counts KaTeX's stylesheet and the formulas the build typeset for it; KaTeX's
 * script only if the build typeset none (slides.spec.ts checks that a slide's default state needs
 * no KaTeX). Figures and what they leave out: BENCHMARKS.md.
 */
interface Measured {
  deck: number;
  slides: { id: string; bytes: number; katex: false | 'css' | 'js' }[];
}

test('budget: the deck’s first view and every one-slide embed stay within their download budgets', () => {
  const r = measure('dist') as Measured;
  const kib = (b: number): string => `${(b / 1024).toFixed(1)} KiB`;
  expect(r.deck, `deck first view ${kib(r.deck)}`).toBeLessThanOrEqual(DECK_BUDGET);
  const over = r.slides.filter((s) => s.bytes > EMBED_BUDGET).map((s) => `${s.id} ${kib(s.bytes)}`);
  expect(over, `embeds past ${kib(EMBED_BUDGET)}`).toEqual([]);
  expect(r.slides.length).toBeGreaterThan(40);
  // every slide with formulas has them typeset at build time: none downloads KaTeX's script to open
  expect(r.slides.filter((s) => s.katex === 'js').map((s) => s.id), 'slides without src/slides/typeset/<id>.formulas').toEqual([]);
});
