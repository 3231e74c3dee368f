import { expect, expectClean, open, section, test } from './fixtures';

// Live formulas rewrite their numbers in place while only the numbers change (scene/formula/formula.ts).
// The independent reference is KaTeX itself: the same state typeset from scratch must read the same.
test('a drag rewrites a live formula in place, and it reads as a fresh typeset of the same state', async ({
  page,
  problems,
}) => {
  await open(page, '#/hermite');
  const s = section(page, 'hermite');
  const eqs = s.locator('.hermite-eqs').first();
  await expect(eqs.locator('.katex')).toHaveCount(1);
  const before = await eqs.innerText();
  await page.evaluate(() => {
    (window as unknown as { __root: Element | null }).__root = document.querySelector(
      'section.present .hermite-eqs .katex',
    );
  });
  const handle = s.locator('.handle').first();
  await handle.focus();
  await page.keyboard.press('Shift+ArrowRight');
  await page.keyboard.press('Shift+ArrowUp');
  const patched = await eqs.innerText();
  expect(patched).not.toBe(before);
  const same = await page.evaluate(
    () =>
      (window as unknown as { __root: Element | null }).__root ===
      document.querySelector('section.present .hermite-eqs .katex'),
  );
  expect(same, 'numbers rewritten in place, not typeset again').toBe(true);
  // Switching the component and back changes the TeX around the numbers: typeset from scratch.
  await s.getByLabel('y', { exact: true }).check();
  await s.getByLabel('x', { exact: true }).check();
  const fresh = await page.evaluate(
    () =>
      (window as unknown as { __root: Element | null }).__root ===
      document.querySelector('section.present .hermite-eqs .katex'),
  );
  expect(fresh, 'typeset again after a change of the TeX').toBe(false);
  expect(await eqs.innerText()).toBe(patched);
  expect(patched).toContain('−'); // a true minus sign, as KaTeX typesets it
  // Every formula came typeset by the build (the component's other frame from the slide's rest of
  // them, src/slides/hermite/typeset.more.formulas): KaTeX's script was never fetched.
  const scripts = await page.evaluate(() =>
    performance.getEntriesByType('resource').map((e) => e.name.replace(/.*\//, '')),
  );
  expect(scripts.filter((n) => /^katex-.*\.js$/.test(n))).toEqual([]);
  expectClean(problems);
});

// Reflowed on a phone, a formula wider than the column breaks onto lines (or shows its narrow form)
// instead of scrolling sideways; the matrix entries stay pointable, the predict options touch-sized.
test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, hasTouch: true, isMobile: true });

  test('no formula scrolls sideways: products a factor a line, narrow forms; predict options full width and 44 px tall', async ({
    page,
    problems,
  }) => {
    await open(page, '#/hermite-matrix', '?view=slides');
    await expect(page.locator('html')).toHaveClass(/\blayout-reflow\b/);
    for (const id of [
      'hermite-matrix',
      'catmull-rom-matrix',
      'bezier',
      'speed-pipeline',
      'hermite',
      'hermite-blending',
      'sine-linear-ease',
      'bezier-composite',
    ]) {
      await page.evaluate(
        (id) => (window as unknown as { __deck: { goTo(id: string): Promise<void> } }).__deck.goTo(id),
        id,
      );
      const s = section(page, id);
      await expect(s.locator('.formula .katex:visible').first()).toBeVisible();
      const wide = await s.evaluate((el) =>
        [...el.querySelectorAll<HTMLElement>('.formula')]
          .filter((f) => f.offsetParent !== null && f.scrollWidth > f.clientWidth + 1)
          .map((f) => `${f.textContent!.slice(0, 30)}: ${f.scrollWidth} > ${f.clientWidth}`),
      );
      expect(wide, `${id}: formulas that scroll sideways`).toEqual([]);
      if (id === 'hermite-matrix') {
        // M and B on lines of their own: B's first entry below M's last row, every entry still there
        const mb = s.locator('.formula:has([data-entry^="b-"])');
        await expect(mb.locator('[data-entry]')).toHaveCount(16 + 8);
        const m = (await mb.locator('[data-entry="m-3-0"]').boundingBox())!;
        const b = (await mb.locator('[data-entry="b-0-0"]').boundingBox())!;
        expect(b.y, 'B starts below M').toBeGreaterThan(m.y + m.height - 1);
      }
      if (id === 'bezier-composite') {
        const field = (await s.locator('.predict .control-choices').boundingBox())!;
        for (const label of await s.locator('.predict .control-choices label').all()) {
          const r = (await label.boundingBox())!;
          expect(r.height, 'a prediction option is a touch target').toBeGreaterThanOrEqual(44);
          expect(r.width, 'a prediction option takes the box’s width').toBeGreaterThan(field.width - 60);
        }
      }
    }
    expectClean(problems);
  });
});
