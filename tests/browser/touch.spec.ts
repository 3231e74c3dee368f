import type { CDPSession, Page } from '@playwright/test';
import { currentSlide, expect, expectClean, open, params, section, test } from './fixtures';

test.use({ hasTouch: true });

/** A one-finger swipe through the DevTools protocol, as a phone sends it. */
async function swipe(page: Page, cdp: CDPSession, from: { x: number; y: number }, dx: number, dy = 0): Promise<void> {
  const at = (x: number, y: number) => [{ x, y, id: 1, radiusX: 4, radiusY: 4, force: 1 }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(from.x, from.y) });
  for (let i = 1; i <= 8; i++) {
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(from.x + (dx * i) / 8, from.y + (dy * i) / 8) });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await page.waitForTimeout(300);
}

test('a swipe turns the slide, except when it starts on a demo canvas or a handle', async ({ page, problems }) => {
  await open(page, '#/keyframing');
  const cdp = await page.context().newCDPSession(page);
  const s = section(page, 'keyframing');
  // On the panel: the deck stays.
  const view = (await s.locator('.panel-view').boundingBox())!;
  await swipe(page, cdp, { x: view.x + view.width * 0.8, y: view.y + view.height * 0.9 }, -300);
  expect(await currentSlide(page)).toBe('keyframing');
  // Dragging a handle by touch moves the key, and the deck stays.
  const before = (await params(page)) as { keys: number[][] };
  const h = (await s.locator('.handle').first().boundingBox())!;
  await swipe(page, cdp, { x: h.x + h.width / 2, y: h.y + h.height / 2 }, 60, -40);
  expect(await currentSlide(page)).toBe('keyframing');
  const after = (await params(page)) as { keys: number[][] };
  expect(after.keys[0]![0]!).toBeGreaterThan(before.keys[0]![0]!);
  // On the title: a swipe to the left is the next slide.
  const title = (await s.locator('h2').boundingBox())!;
  await swipe(page, cdp, { x: title.x + Math.min(40, title.width / 2), y: title.y + title.height / 2 }, -400);
  await expect.poll(() => currentSlide(page)).not.toBe('keyframing');
  expectClean(problems);
});
