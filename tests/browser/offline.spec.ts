import { currentSlide, drawsInside, expect, expectClean, open, section, test } from './fixtures';

test.use({ serviceWorkers: 'allow' });

test("after one visit the deck opens offline: the service worker serves every slide's demo", async ({
  context,
  page,
  problems,
}) => {
  test.setTimeout(120_000);
  await open(page, '#/title');
  // The worker has precached the build and controls the page.
  await page.evaluate(() => navigator.serviceWorker.ready.then(() => undefined));
  await page.waitForFunction(() => !!navigator.serviceWorker.controller, null, { timeout: 60_000 });
  expect(
    await page.evaluate(() => document.querySelector('link[rel="manifest"]')?.getAttribute('href')),
  ).toBe('./manifest.webmanifest');

  await context.setOffline(true);
  // Three slides never opened online, each loaded afresh (reload) with the network down.
  for (const id of ['hermite', 'speed-pipeline', 'sine-vs-parabolic']) {
    await page.goto(`./#/${id}`);
    await page.reload();
    await page.waitForSelector('html[data-ready="1"]', { timeout: 30_000 });
    expect(await currentSlide(page)).toBe(id);
    await expect(section(page, id).locator('.mount-error')).toHaveCount(0);
    expect(await drawsInside(page, section(page, id).locator('.panel-view').first())).toBe(true);
  }
  // An embed too (the same page, its query word ignored by the cache).
  await page.goto('./?embed#/bezier');
  await page.waitForSelector('html[data-ready="1"]', { timeout: 30_000 });
  expect(await currentSlide(page)).toBe('bezier');
  await context.setOffline(false);
  expectClean(problems);
});
