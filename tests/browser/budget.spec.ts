import { expect, test } from '@playwright/test';
// @ts-expect-error: a plain .mjs script without declarations
import { DECK_BUDGET, EMBED_BUDGET, measure } from '../../scripts/budget.mjs';

/**
 * The download budget, read off the built dist/ (no page load): JS + CSS gzipped, KaTeX counted
 * where a slide's demo imports the formula module. Figures and what they leave out: BENCHMARKS.md.
 */
interface Measured {
  deck: number;
  katex: number;
  slides: { id: string; bytes: number; katex: boolean }[];
}
/**
 * Slides that typeset formulas download KaTeX (83 KiB) on top of the 236 KiB entry: on 2026-12-21
 * 323–343 KiB, over the 280 KiB target (BENCHMARKS.md). This ceiling keeps them from
 * growing further while that is open; it is not the target.
 */
const KATEX_EMBED_CEILING = 352 * 1024;

test('budget: the deck’s first view and every one-slide embed stay within their download budgets', () => {
  const r = measure('dist') as Measured;
  const kib = (b: number): string => `${(b / 1024).toFixed(1)} KiB`;
  expect(r.deck, `deck first view ${kib(r.deck)}`).toBeLessThanOrEqual(DECK_BUDGET);
  const over = r.slides
    .filter((s) => s.bytes > (s.katex ? KATEX_EMBED_CEILING : EMBED_BUDGET))
    .map((s) => `${s.id} ${kib(s.bytes)}`);
  expect(over, 'embeds past their budget').toEqual([]);
  expect(r.slides.length).toBeGreaterThan(40);
});
