import { drawsInside, expect, expectClean, open, params, section, test } from './fixtures';
import { decodePng } from './lib/png';

const goTo = (page: import('@playwright/test').Page, id: string): Promise<void> =>
  page.evaluate(
    (x) => (window as unknown as { __deck: { goTo(id: string): Promise<void> } }).__deck.goTo(x),
    id,
  );

/**
 * Issue 16's new pictures on the Hermite, Bézier, Catmull-Rom and continuity slides, on one page
 * load: each draws, reacts, and reads what src/math computes.
 */
test('continuity κ(u), equal-u ticks, matrix entries, product step-through, hodograph', async ({
  page,
  problems,
}) => {
  test.setTimeout(180_000);
  await open(page, '#/continuity');
  let s = section(page, 'continuity');
  // κ(u) beside each comb, and predict "C1 or C2?": the arcs start C1, the curvature steps 1 → −1
  const kappa = s.locator('.plot.continuity-kappa');
  await expect(kappa).toHaveCount(2);
  expect(await drawsInside(page, kappa.first().locator('.panel-view')), 'the κ plot draws').toBe(true);
  await expect(s.locator('.panel-alt').first()).toContainText('step from 1.00 to -1.00');
  await s.getByLabel('C2: it looks smooth').check();
  await s.getByRole('button', { name: 'Reveal the answer' }).click();
  await expect(s.locator('.predict-verdict')).toContainText('Not quite');
  await expect(s.locator('.world-label', { hasText: 'κ steps: C1' }).first()).toBeVisible();
  await s.getByRole('button', { name: 'C2', exact: true }).click();
  await expect(s.locator('.predict-verdict')).toContainText('κ has no step');

  // Equal-u ticks: the toggle draws marks across the curve, in the permalink
  await goTo(page, 'catmull-rom');
  s = section(page, 'catmull-rom');
  const view = s.locator('.panel-view').first();
  const before = await view.screenshot();
  await s.getByLabel(/^Ticks at u = 0/).check();
  await page.waitForTimeout(300);
  expect((await params(page)) as { ticks: boolean }).toMatchObject({ ticks: true });
  expect(before.equals(await view.screenshot()), 'the ticks draw').toBe(false);

  // Pointing at an entry of M lights the row of B it multiplies (column 4 of M: p′_{i+1})
  await goTo(page, 'hermite-matrix');
  s = section(page, 'hermite-matrix');
  await s.locator('[data-entry="m-2-3"]').focus();
  await expect(s.locator('[data-entry^="b-3-"].entry-lit')).toHaveCount(2);
  await expect(s.locator('.world-label', { hasText: 'p′2 × 0' })).toBeVisible();
  await s.getByLabel('i = 2: p2 → p3').check();
  expect((await params(page)) as { seg: string }).toMatchObject({ seg: '2' });

  // H × T(s) built entry by entry: the first entry is 2·0 + (−2)·0 + 1·(−s) + 1·0 = −s
  await goTo(page, 'catmull-rom-matrix');
  s = section(page, 'catmull-rom-matrix');
  await s.getByRole('button', { name: 'clear H × T(s)' }).click();
  await s.getByRole('button', { name: 'next entry of H × T(s)' }).click();
  await expect(s.locator('.product-steps-where')).toHaveText('1 of 16 entries');
  await expect(s.locator('.cr-steps .formula')).toContainText('−0.50');
  await expect(s.locator('[data-entry="t-2-0"].entry-lit')).toHaveCount(1);

  // The hodograph draws and follows u
  await goTo(page, 'bezier');
  s = section(page, 'bezier');
  const hodo = s.locator('.bezier-hodograph');
  expect(await drawsInside(page, hodo.locator('.panel-view')), 'the hodograph draws').toBe(true);
  const was = await hodo.locator('.panel-alt').textContent();
  await s.getByLabel('u', { exact: true }).focus();
  await page.keyboard.press('ArrowRight');
  await expect(hodo.locator('.panel-alt')).not.toHaveText(was ?? '');
  await expect(hodo.locator('.panel-alt')).toContainText('At u = 0.51');
  // Pointing at H's column 3 rings P′(0), the Hermite term it multiplies (row 1: weight 1);
  // M_B's column 1 multiplies p1 (row 1: weight −1)
  await s.locator('[data-entry="h-0-2"]').focus();
  await expect(s.locator('[data-entry="h-0-2"].entry-lit')).toHaveCount(1);
  await expect(s.locator('[data-entry^="c-2-"].entry-lit')).toHaveCount(4);
  await expect(s.locator('.world-label', { hasText: 'P′(0) × 1' })).toBeVisible();
  // every entry of the product is hit where it is shown (no KaTeX box over it), so hover reaches it
  const missed = await s.locator('[data-entry]').evaluateAll((es) =>
    es
      .filter((e) => {
        const r = e.getBoundingClientRect();
        return (
          document.elementFromPoint(r.left + r.width / 2, r.top + r.height / 2)?.closest('[data-entry]') !== e
        );
      })
      .map((e) => (e as HTMLElement).dataset.entry),
  );
  expect(missed, 'entries covered by another box').toEqual([]);
  await s.locator('[data-entry="mb-0-0"]').hover();
  await expect(s.locator('.world-label', { hasText: 'p1 × −1' })).toBeVisible();
  expectClean(problems);
});

/**
 * The farthest any handle of the slide's first panel sits from the picture's ink (the curve, the
 * polygon or an arrow drawn through that point), in screen px: handles and labels hidden, the
 * panel's pixels read from a screenshot, the nearest dark pixel searched within 60 px.
 */
async function handleGap(page: import('@playwright/test').Page, id: string): Promise<number> {
  const view = section(page, id).locator('.panel-view').first();
  const box = (await view.boundingBox())!;
  const centres = await view.locator('.handle:not([hidden])').evaluateAll((hs) =>
    hs.map((h) => {
      const r = h.getBoundingClientRect();
      return [r.left + r.width / 2, r.top + r.height / 2] as const;
    }),
  );
  const hide = await page.addStyleTag({
    content: '.handle, .world-label { visibility: hidden !important; }',
  });
  const shot = decodePng(await page.screenshot({ clip: box }));
  await hide.evaluate((s) => (s as Element).remove());
  let worst = 0;
  for (const [hx, hy] of centres) {
    let best = Infinity;
    const [cx, cy] = [hx - box.x, hy - box.y];
    for (let y = Math.max(0, Math.round(cy - 60)); y < Math.min(shot.height, cy + 60); y++)
      for (let x = Math.max(0, Math.round(cx - 60)); x < Math.min(shot.width, cx + 60); x++) {
        const o = 4 * (y * shot.width + x);
        if (shot.rgba[o]! + shot.rgba[o + 1]! + shot.rgba[o + 2]! < 600)
          best = Math.min(best, Math.hypot(x - cx, y - cy));
      }
    worst = Math.max(worst, best);
  }
  return worst;
}

test('under load a fresh page draws the curve under its handles (bezier, hermite-blending, bezier-composite)', async ({
  page,
  problems,
}) => {
  test.setTimeout(120_000);
  // A slow main thread: the layout settles over many frames while KaTeX, fonts and the side column arrive.
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Emulation.setCPUThrottlingRate', { rate: 4 });
  await open(page, '#/bezier');
  for (const id of ['bezier', 'hermite-blending', 'bezier-composite']) {
    if (id !== 'bezier') {
      await cdp.send('Emulation.setCPUThrottlingRate', { rate: 1 }); // the slow part is the fresh load
      await goTo(page, id);
    }
    // each handle's point is drawn: within 4 px of the ink (a 5 px curve through the point's centre)
    await expect
      .poll(() => handleGap(page, id), { message: `${id}: handles on the picture`, timeout: 30_000 })
      .toBeLessThan(4);
  }
  expectClean(problems);
});
