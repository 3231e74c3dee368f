import type { Page } from '@playwright/test';
import { rungeFit } from '../../src/math';
import { drawsInside, expect, expectClean, open, params, section, test } from './fixtures';

/** A mouse drag of a named handle by (dx, dy) CSS pixels, in ten steps. */
async function drag(page: Page, id: string, label: string, dx: number, dy: number): Promise<void> {
  const b = (await section(page, id).locator(`[aria-label^="${label}"]`).first().boundingBox())!;
  const [x, y] = [b.x + b.width / 2, b.y + b.height / 2];
  await page.mouse.move(x, y);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) await page.mouse.move(x + (dx * i) / 10, y + (dy * i) / 10);
  await page.mouse.up();
}
const goTo = (page: Page, id: string): Promise<void> =>
  page.evaluate(
    (id) => (window as unknown as { __deck: { goTo(id: string): Promise<void> } }).__deck.goTo(id),
    id,
  );

/**
 * Issue 16 (keyframes and curves, one page load): the title's frames, composite-segments' moved
 * segments, spatial keyframing's depth under a plain drag, local-vs-global's weight plots and
 * lagrange-wiggle's small multiples draw, react, and say the numbers of src/math.
 */
test('teaching pictures: frames, moved segments, fixed depth, weights, small multiples', async ({
  page,
  problems,
}) => {
  test.setTimeout(120_000);
  await open(page, '#/title');
  await expect(section(page, 'title').locator('figcaption')).toHaveText(
    'Keys at frames 0, 5, 10, 15, 20; 16 in-betweens, 4 per gap',
  );

  await goTo(page, 'composite-segments');
  const cs = section(page, 'composite-segments');
  await expect(cs.locator('.readout-line', { hasText: 'Last drag moved' })).toContainText('nothing yet');
  await drag(page, 'composite-segments', 'p4', 0, -80);
  // Catmull-Rom: p4 moves the four segments around it, never segment 1
  await expect(cs.locator('.readout-line', { hasText: 'Last drag moved' })).toContainText(
    'segments 2, 3, 4, 5 of 5',
  );
  await cs.getByLabel('Natural cubic').check();
  await drag(page, 'composite-segments', 'p4', 0, 60);
  await expect(cs.locator('.readout-line', { hasText: 'Last drag moved' })).toContainText(
    'segments 1, 2, 3, 4, 5 of 5',
  );

  // Three's OrbitControls arrive on demand (scene/panel/orbit.ts): held back here until the student has
  // pressed on the 3-D panel, to show a drag begun before they attach still turns the view.
  let release = (): void => {};
  const held = new Promise<void>((r) => (release = r));
  let asked = false;
  await page.route(/\/OrbitControls-[^/]*\.js$/, async (route) => {
    asked = true;
    await held;
    await route.continue();
  });
  await goTo(page, 'spatial-keyframing');
  await expect.poll(() => asked, 'a 3-D panel asks for the orbit controls').toBe(true);
  const z0 = ((await params(page)) as { cursor: number[][] }).cursor[0]![2];
  const grip = section(page, 'spatial-keyframing').locator('[aria-label^="cursor"]').first();
  const centre = async (): Promise<[number, number]> => {
    const b = (await grip.boundingBox())!;
    return [b.x + b.width / 2, b.y + b.height / 2];
  };
  const [gx, gy] = await centre();
  // one jump of the pointer (a fast flick: no chain of small moves to converge on it)
  await page.mouse.move(gx, gy);
  await page.mouse.down();
  await page.mouse.move(gx - 50, gy - 60);
  await page.mouse.up();
  // in the tilted view the point lands under the pointer (1.5 px: the state is quantised to 0.01)
  await expect
    .poll(async () => Math.max(...(await centre()).map((v, i) => Math.abs(v - [gx - 50, gy - 60][i]!))))
    .toBeLessThan(1.5);
  const after = ((await params(page)) as { cursor: number[][] }).cursor[0]!;
  expect(after[2], 'a plain drag keeps the depth').toBe(z0);
  expect(after[0]).not.toBe(0);
  await expect(section(page, 'spatial-keyframing')).toContainText('overshoots the keys');
  // A drag on the panel's empty corner, pressed while the controls are still on their way, turns the
  // view (the grip follows its point across the screen) and leaves the state alone.
  const still = await centre();
  const corner = (await section(page, 'spatial-keyframing').locator('.panel-3d .panel-view').boundingBox())!;
  let x = corner.x + 12;
  const y = corner.y + corner.height - 12;
  await page.mouse.move(x, y);
  await page.mouse.down();
  release();
  await expect
    .poll(async () => {
      x += 6;
      await page.mouse.move(x, y);
      return Math.hypot(...(await centre()).map((v, i) => v - still[i]!));
    }, 'the view turns under an early drag')
    .toBeGreaterThan(10);
  await page.mouse.up();
  expect(((await params(page)) as { cursor: number[][] }).cursor[0], 'orbiting moves no point').toEqual(
    after,
  );

  await goTo(page, 'local-vs-global');
  const lg = section(page, 'local-vs-global');
  const weights = lg.locator('.plot');
  await expect(weights).toHaveCount(2);
  await expect(weights.first().locator('figcaption')).toHaveText('Weights over u: reveal first');
  await lg.getByLabel('all of Lagrange, only near p3 for Catmull-Rom').check();
  await lg.getByRole('button', { name: 'Reveal the answer' }).click();
  await expect(weights.first().locator('figcaption')).toHaveText('Lagrange: weight of p3 (thick)');
  await expect(lg.locator('.predict-verdict')).toContainText('Right');
  await expect(lg.locator('.predict-answer')).toContainText('exactly 0 beyond u = 0.67');
  expect(await drawsInside(page, weights.nth(1).locator('.panel-view')), 'the Catmull-Rom weights draw').toBe(
    true,
  );

  await goTo(page, 'lagrange-wiggle');
  const lw = section(page, 'lagrange-wiggle');
  const multiples = lw.locator('.wiggle-multiples figcaption');
  await expect(multiples).toHaveText(['P2: ?', 'P4: ?', 'P6: ?', 'P8: ?']);
  await lw.getByRole('button', { name: 'Reveal the answer' }).click();
  await expect(multiples).toHaveText(
    [2, 4, 6, 8].map((n) => `P${n}: error ${rungeFit(n).lagrange.error.toFixed(2)}`),
  );
  // the answer follows the degree: at n = 2 the worst error is on the flanks, about the spline's
  await lw.getByRole('slider', { name: /Degree n/ }).focus();
  await page.keyboard.press('Home');
  const f2 = rungeFit(2);
  await expect(lw.locator('.predict-answer')).toContainText(
    `P2 goes wrong on the bell's sides, between the knots (x = ±${Math.abs(f2.lagrange.x).toFixed(2)})`,
  );
  await expect(lw.locator('.predict-answer')).toContainText("about the spline's error");
  // with the answer shown, the side column fits the slide at every degree: the exercise heading is
  // inside it, not scrolled to the bottom edge
  for (let n = 2; n <= 12; n++) {
    if (n > 2) await page.keyboard.press('ArrowRight');
    const fit = await lw.locator('.demo-side').evaluate((side) => {
      const h = side.querySelector('.exercise')!.getBoundingClientRect();
      return {
        over: side.scrollHeight - side.clientHeight,
        headingInside:
          h.top >= side.getBoundingClientRect().top && h.top + 60 <= side.getBoundingClientRect().bottom,
      };
    });
    expect(fit, `n = ${n}`).toEqual({ over: 0, headingInside: true });
  }
  expectClean(problems);
});
