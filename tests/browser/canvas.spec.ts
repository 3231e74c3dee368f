import { expect, expectClean, open, section, test } from './fixtures';

type Box = { left: number; top: number; right: number; bottom: number };
const boxOf = (sel: string) => {
  const r = document.querySelector(sel)!.getBoundingClientRect();
  return { left: r.left, top: r.top, right: r.right, bottom: r.bottom };
};

// Without a GPU every pixel of the shared canvas costs on every frame (BENCHMARKS.md): it covers
// the box around the slide's WebGL panels, not the window, and a flat plot stays out of it.
test('the shared canvas covers the WebGL panels and no more; a flat plot draws itself in Canvas 2D', async ({
  page,
  problems,
}) => {
  await open(page, '#/sine-ease');
  await page.evaluate(() => (window as unknown as { __deck: { pause(): void } }).__deck.pause()); // a still picture to compare
  await page.waitForTimeout(300);
  const canvas: Box = await page.evaluate(boxOf, '.gl-canvas');
  const chart: Box = await page.evaluate(boxOf, 'section.present .panel-view');
  const sin: Box = await page.evaluate(boxOf, 'section.present .sine-ease-piece .panel-view');
  const win = page.viewportSize()!;
  expect(canvas.left).toBeLessThanOrEqual(chart.left + 1);
  expect(canvas.top).toBeLessThanOrEqual(chart.top + 1);
  expect(canvas.right).toBeGreaterThanOrEqual(chart.right - 1);
  expect(canvas.right).toBeLessThan(sin.left); // the flat plot is not under the WebGL canvas
  expect((canvas.right - canvas.left) * (canvas.bottom - canvas.top)).toBeLessThan(
    0.6 * win.width * win.height,
  );
  // The flat plot's picture: hiding its Canvas 2D changes what is seen there.
  const view = section(page, 'sine-ease').locator('.sine-ease-piece .panel-view');
  const shown = await view.screenshot({ animations: 'disabled' });
  expect((await view.screenshot({ animations: 'disabled' })).equals(shown), 'still').toBe(true);
  await page.evaluate(() =>
    document
      .querySelector<HTMLElement>('section.present .sine-ease-piece .fallback-2d')!
      .style.setProperty('visibility', 'hidden'),
  );
  expect((await view.screenshot({ animations: 'disabled' })).equals(shown)).toBe(false);
  expectClean(problems);
});

// A running CSS animation restyles the page before every frame, and the stage's first box read of
// the frame then pays for it (BENCHMARKS.md: reveal's bouncing arrow and sliding progress bar).
test('nothing animates in CSS once a slide has been shown: after load and after a slide change', async ({
  page,
  problems,
}) => {
  const running = () =>
    document
      .getAnimations()
      .filter((a) => a.playState === 'running')
      .map((a) => (a as CSSAnimation).animationName ?? (a as CSSTransition).transitionProperty ?? String(a));
  await open(page, '#/title');
  await page.waitForTimeout(500);
  expect(await page.evaluate(running)).toEqual([]);
  await page.keyboard.press('ArrowRight');
  // reveal's arrows fade in once (0.2 s) on leaving slide 1; what must not be is one that keeps running.
  await expect.poll(() => page.evaluate(running), { timeout: 10_000 }).toEqual([]);
  expectClean(problems);
});
