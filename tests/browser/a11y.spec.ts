import { expect, expectClean, open, section, slideIds, test } from './fixtures';
import { axe } from './lib/axe';

// Per-slide axe runs in the light and dark themes and the keyboard-only check live in
// slides.spec.ts (one page load per slide); here: reduced motion over the whole deck, and the
// slide-change announcement.

test.describe('with prefers-reduced-motion', () => {
  test.use({ reducedMotion: 'reduce' });
  test('no slide moves by itself, every slide can still be stepped, and axe finds no violation', async ({
    page,
    problems,
  }) => {
    test.setTimeout(300_000);
    await open(page, '#/title');
    const moving: string[] = [];
    for (const id of slideIds()) {
      await page.evaluate(
        (id) => (window as unknown as { __deck: { goTo(id: string): void } }).__deck.goTo(id),
        id,
      );
      await page.evaluate(() => document.fonts.ready);
      await page.waitForTimeout(500);
      expect(
        await page.evaluate(() => (window as unknown as { __deck: { playing(): boolean } }).__deck.playing()),
        id,
      ).toBe(false);
      // Still means: two pictures 0.5 s apart are equal, given a moment to settle (a late font or
      // a formula typeset after KaTeX arrives is not motion). Motion keeps changing the picture.
      const s = section(page, id);
      let a = await s.screenshot();
      let still = false;
      for (let i = 0; i < 3 && !still; i++) {
        await page.waitForTimeout(500);
        const b = await s.screenshot();
        still = b.equals(a);
        a = b;
      }
      if (!still) moving.push(id);
      expect(await axe(page, id), `axe ${id}`).toEqual([]);
    }
    expect(moving, 'slides whose picture changed with nobody touching them').toEqual([]);
    // Stepping still works: the clock steps with L.
    await page.evaluate(() =>
      (window as unknown as { __deck: { goTo(id: string): void } }).__deck.goTo('title'),
    );
    const bar = section(page, 'title').locator('.clock-value');
    const t0 = await bar.textContent();
    await page.keyboard.press('l');
    await expect(bar).not.toHaveText(t0 ?? '');
    expectClean(problems);
  });
});

test('a slide change is announced once, in words', async ({ page }) => {
  await open(page, '#/title');
  await page.keyboard.press('ArrowRight');
  await expect(page.locator('#announcer')).toHaveText(/^Slide 2 of \d+: /);
  await expect(page.locator('[aria-live="polite"], [aria-live="assertive"]')).toHaveCount(1);
});
