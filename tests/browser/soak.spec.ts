import fc from 'fast-check';
import { expect, glContexts, open, slideIds, test } from './fixtures';

/**
 * A simulated lecture, fast-forwarded with Playwright's fake clock: every slide visited many
 * times, dragging, playing, resizing (tiny to huge), switching theme, opening and closing the
 * speaker view. `npm test` runs a short form; `npm run soak` (SOAK=full) at least 30 minutes of
 * slide time.
 */
const FULL = process.env.SOAK === 'full';
const SLIDE_TIME_MS = FULL ? 31 * 60_000 : 8 * 60_000;
const PER_VISIT_MS = 20_000;
const SIZES = [
  [1280, 720],
  [320, 240],
  [2560, 1440],
  [390, 844],
  [1024, 768],
] as const;

test(`soak: ${SLIDE_TIME_MS / 60_000} minutes of lecture`, async ({ page, context, problems }) => {
  test.setTimeout(FULL ? 3_600_000 : 400_000);
  await page.clock.install();
  await open(page, '#/title');
  const ids = slideIds();
  const rand = fc.sample(fc.integer({ min: 0, max: 1_000_000 }), { seed: 42, numRuns: 10_000 });
  let r = 0;
  const next = (n: number): number => rand[r++ % rand.length]! % n;
  const heap = (): Promise<number> =>
    page.evaluate(
      () => (performance as unknown as { memory?: { usedJSHeapSize: number } }).memory?.usedJSHeapSize ?? 0,
    );
  const heap0 = await heap();
  let elapsed = 0;
  let visits = 0;
  while (elapsed < SLIDE_TIME_MS) {
    const id = ids[visits < ids.length ? visits : next(ids.length)]!;
    await page.evaluate(
      (id) => (window as unknown as { __deck: { goTo(id: string): void } }).__deck.goTo(id),
      id,
    );
    const action = next(6);
    const handle = page.locator(`section[data-slide="${id}"] .handle:visible`).first();
    if (action <= 2 && (await handle.count()) > 0) {
      const box = await handle.boundingBox();
      if (box) {
        await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
        await page.mouse.down();
        for (let i = 0; i < 5; i++) await page.mouse.move(box.x + 10 * i, box.y + 6 * i);
        await page.mouse.up();
      }
    } else if (action === 3) {
      const [w, h] = SIZES[next(SIZES.length)]!;
      await page.setViewportSize({ width: w, height: h });
    } else if (action === 4) {
      await page.keyboard.press('d');
    } else if (action === 5 && visits % 7 === 0) {
      const speaker = await context.newPage();
      await speaker.goto(`./?speaker#/${id}`);
      await speaker.waitForSelector('html[data-ready="1"]');
      await speaker.close();
    }
    await page.keyboard.press('k');
    await page.clock.runFor(PER_VISIT_MS);
    elapsed += PER_VISIT_MS;
    visits++;
  }
  await page.setViewportSize({ width: 1280, height: 720 });
  await page.evaluate(() =>
    (window as unknown as { __deck: { goTo(id: string): void } }).__deck.goTo('title'),
  );
  await page.clock.runFor(1000);
  expect(visits).toBeGreaterThanOrEqual(Math.min(ids.length, SLIDE_TIME_MS / PER_VISIT_MS));
  expect(await glContexts(page)).toBe(1);
  const grown = (await heap()) - heap0;
  expect(grown, 'heap growth after the lecture (bytes)').toBeLessThan(64 * 1024 * 1024);
  expect(problems.page).toEqual([]);
  expect(problems.console).toEqual([]);
});
