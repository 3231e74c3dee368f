import type { Page } from '@playwright/test';
import { drawsInside, expect, expectClean, open, params, section, slideIds, test } from './fixtures';

/**
 * Every slide of the lecture: it opens under its id, its demo draws, and it reacts to one
 * interaction (a drag of its first handle, else a key press on its first slider, else its clock).
 */
for (const id of slideIds()) {
  test(`slide ${id}: opens, draws and reacts`, async ({ page, problems }) => {
    await open(page, `#/${id}`);
    const s = section(page, id);
    await expect(s).toHaveClass(/present/);
    await expect(s.locator('.mount-error')).toHaveCount(0);
    const views = s.locator('.panel-view');
    expect(await views.count(), 'a slide has at least one panel').toBeGreaterThan(0);
    expect(await drawsInside(page, views.first()), 'the first panel draws').toBe(true);
    const before = JSON.stringify(await params(page));
    const picture = await s.screenshot();
    await interact(page, id);
    await page.waitForTimeout(300);
    const after = JSON.stringify(await params(page));
    const changed = after !== before || !picture.equals(await s.screenshot());
    expect(changed, 'one interaction changes the state or the picture').toBe(true);
    expect(await s.innerText()).not.toMatch(/\bNaN\b/);
    expectClean(problems);
  });
}

async function interact(page: Page, id: string): Promise<void> {
  const s = section(page, id);
  const handle = s.locator('.handle:visible').first();
  if ((await handle.count()) > 0) {
    const box = (await handle.boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 30, box.y + box.height / 2 + 20, { steps: 5 });
    await page.mouse.up();
    return;
  }
  const range = s.locator('.demo-side input[type=range], .slide-body input[type=range]:not(.clock-scrub)').first();
  if ((await range.count()) > 0) {
    await range.focus();
    for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
    return;
  }
  await page.keyboard.press('k');
  await page.waitForTimeout(400);
}
