import { expect, expectClean, open, section, test } from './fixtures';

// Live formulas rewrite their numbers in place while only the numbers change (scene/formula.ts).
// The independent reference is KaTeX itself: the same state typeset from scratch must read the same.
test('a drag rewrites a live formula in place, and it reads as a fresh typeset of the same state', async ({ page, problems }) => {
  await open(page, '#/hermite');
  const s = section(page, 'hermite');
  const eqs = s.locator('.hermite-eqs').first();
  await expect(eqs.locator('.katex')).toHaveCount(1);
  const before = await eqs.innerText();
  await page.evaluate(() => {
    (window as unknown as { __root: Element | null }).__root = document.querySelector('section.present .hermite-eqs .katex');
  });
  const handle = s.locator('.handle').first();
  await handle.focus();
  await page.keyboard.press('Shift+ArrowRight');
  await page.keyboard.press('Shift+ArrowUp');
  const patched = await eqs.innerText();
  expect(patched).not.toBe(before);
  const same = await page.evaluate(
    () => (window as unknown as { __root: Element | null }).__root === document.querySelector('section.present .hermite-eqs .katex'),
  );
  expect(same, 'numbers rewritten in place, not typeset again').toBe(true);
  // Switching the component and back changes the TeX around the numbers: typeset from scratch.
  await s.getByLabel('y', { exact: true }).check();
  await s.getByLabel('x', { exact: true }).check();
  const fresh = await page.evaluate(
    () => (window as unknown as { __root: Element | null }).__root === document.querySelector('section.present .hermite-eqs .katex'),
  );
  expect(fresh, 'typeset again after a change of the TeX').toBe(false);
  expect(await eqs.innerText()).toBe(patched);
  expect(patched).toContain('−'); // a true minus sign, as KaTeX typesets it
  // Every formula came typeset by the build (the component's other frame from the slide's rest of
  // them, src/slides/typeset/hermite.more.formulas): KaTeX's script was never fetched.
  const scripts = await page.evaluate(() => performance.getEntriesByType('resource').map((e) => e.name.replace(/.*\//, '')));
  expect(scripts.filter((n) => /^katex-.*\.js$/.test(n))).toEqual([]);
  expectClean(problems);
});
