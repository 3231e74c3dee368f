import { cpSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { drawsInside, expect, section, test } from './fixtures';

// A lecturer with the deck on a USB stick and no Node: dist/index.html opened as a file:// URL.
const fileURL = (dir: string): string => pathToFileURL(join(resolve(dir), 'index.html')).href;

test('dist/index.html opened from disk (file://) runs the deck under its CSP: demos, formulas, → and a deep link', async ({
  page,
  problems,
}) => {
  await page.goto(`${fileURL('dist')}#/hermite-matrix`);
  await page.waitForSelector('html[data-ready="1"]', { timeout: 30_000 });
  expect(
    await page.evaluate(() => (window as unknown as { __deck: { slide(): string } }).__deck.slide()),
  ).toBe('hermite-matrix');
  const s = section(page, 'hermite-matrix');
  await expect(s.locator('.katex').first()).toBeVisible();
  // KaTeX's fonts come inlined with the classic build: its math font is in use, not a fallback.
  expect(await page.evaluate(() => document.fonts.check('20px KaTeX_Main'))).toBe(true);
  expect(await drawsInside(page, s.locator('.panel-view').first())).toBe(true);
  // The next slide's demo is in the same script: → shows it without fetching a chunk.
  await page.keyboard.press('ArrowRight');
  await expect
    .poll(() => page.evaluate(() => (window as unknown as { __deck: { slide(): string } }).__deck.slide()))
    .not.toBe('hermite-matrix');
  await expect(page).toHaveURL(/#\/[a-z0-9-]+$/);
  expect(problems.page).toEqual([]);
  expect(problems.csp).toEqual([]);
  // The only console errors are the module build's files, which Chromium refuses on file://.
  for (const e of problems.console)
    expect(e).toMatch(
      /assets\/index-[\w-]+\.(js|css)' from origin 'null' has been blocked by CORS policy|Failed to load resource: net::ERR_FAILED/,
    );
  // A deck started once, not twice.
  await expect(page.locator('.reveal')).toHaveCount(1);
});

test('from disk, when the classic build cannot run either, the page says in one sentence what to do', async ({
  page,
}) => {
  const dir = mkdtempSync(join(tmpdir(), 'deck-file-'));
  try {
    cpSync('dist', dir, { recursive: true });
    rmSync(join(dir, 'file', 'deck.js'));
    await page.goto(`${fileURL(dir)}#/title`);
    await expect(page.locator('.file-help')).toHaveText(
      'This browser will not run the deck from a file: in the deck\'s folder run "python3 -m http.server 8000" and open http://localhost:8000 instead.',
    );
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
