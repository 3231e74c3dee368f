import { drawsInside, expect, expectClean, glContexts, open, section, slideIds, test } from './fixtures';

const ids = slideIds();

test("the overview (O) shows every slide's picture, drawn through the one WebGL context, and the slide is live again after", async ({
  page,
  problems,
}) => {
  test.setTimeout(300_000);
  await open(page, '#/keyframing');
  await page.keyboard.press('o');
  await expect(page.locator('.reveal.overview')).toHaveCount(1);
  // Every section's body gets a picture per panel: the thumbnails are drawn one a frame, nearest first.
  // A section's own body only: a demo may lay itself out with an inner .slide-body (catmull-rom-matrix).
  await page.waitForFunction(
    (n) =>
      [...document.querySelectorAll('section[data-slide] > .slide-body')].filter((b) =>
        b.querySelector('img.panel-snapshot'),
      ).length === n,
    ids.length,
    { timeout: 280_000, polling: 500 },
  );
  // Not blank: each slide's pictures, decoded, differ from their first pixel somewhere.
  const blank = await page.evaluate(async () => {
    const out: string[] = [];
    for (const body of document.querySelectorAll<HTMLElement>('section[data-slide] > .slide-body')) {
      let varied = 0;
      for (const img of body.querySelectorAll<HTMLImageElement>('img.panel-snapshot')) {
        await img.decode();
        const c = document.createElement('canvas');
        c.width = img.naturalWidth;
        c.height = img.naturalHeight;
        const g = c.getContext('2d')!;
        g.drawImage(img, 0, 0);
        const d = g.getImageData(0, 0, c.width, c.height).data;
        let differ = 0;
        for (let i = 0; i < d.length; i += 4)
          if (d[i] !== d[0] || d[i + 1] !== d[1] || d[i + 2] !== d[2] || d[i + 3] !== d[3]) differ++;
        varied = Math.max(varied, differ / (d.length / 4));
      }
      if (!(varied > 0.003)) out.push(body.parentElement!.dataset.slide!);
    }
    return out;
  });
  expect(blank).toEqual([]);
  // A thumbnail is a picture: nothing in it takes the focus.
  expect(
    await page
      .locator('[data-thumbnail] input, [data-thumbnail] .handle')
      .evaluateAll((els) => els.filter((e) => !e.closest('[inert]')).length),
  ).toBe(0);
  expect(await glContexts(page)).toBe(1);

  await page.keyboard.press('Escape');
  await expect(page.locator('.reveal.overview')).toHaveCount(0);
  await expect(page.locator('[data-thumbnail]')).toHaveCount(0);
  await expect(page.locator('img.panel-snapshot')).toHaveCount(0);
  expect(await drawsInside(page, section(page, 'keyframing').locator('.panel-view').first())).toBe(true);
  expectClean(problems);
});
