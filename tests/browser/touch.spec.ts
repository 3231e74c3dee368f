import type { CDPSession, Page } from '@playwright/test';
import { PerspectiveCamera, Vector3 } from 'three';
import { currentSlide, expect, expectClean, open, params, section, test } from './fixtures';

test.use({ hasTouch: true });

/** A one-finger swipe through the DevTools protocol, as a phone sends it. */
async function swipe(
  page: Page,
  cdp: CDPSession,
  from: { x: number; y: number },
  dx: number,
  dy = 0,
): Promise<void> {
  const at = (x: number, y: number) => [{ x, y, id: 1, radiusX: 4, radiusY: 4, force: 1 }];
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(from.x, from.y) });
  for (let i = 1; i <= 8; i++) {
    await cdp.send('Input.dispatchTouchEvent', {
      type: 'touchMove',
      touchPoints: at(from.x + (dx * i) / 8, from.y + (dy * i) / 8),
    });
  }
  await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
  await page.waitForTimeout(300);
}

test('a swipe turns the slide, except when it starts on a demo canvas or a handle', async ({
  page,
  problems,
}) => {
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

test('in an embed (no reveal.js) a swipe steps the slide, except on a demo panel', async ({
  page,
  problems,
}) => {
  await open(page, '#/bezier-composite', '?embed');
  const cdp = await page.context().newCDPSession(page);
  const s = section(page, 'bezier-composite');
  const where = page.locator('.step-where');
  const view = (await s.locator('.panel-view').first().boundingBox())!;
  await swipe(page, cdp, { x: view.x + view.width * 0.8, y: view.y + view.height * 0.5 }, -300);
  await expect(where).toHaveText('step 1 of 2');
  const title = (await s.locator('h2').boundingBox())!;
  const on = { x: title.x + Math.min(200, title.width / 2), y: title.y + title.height / 2 };
  await swipe(page, cdp, on, -300);
  await expect(where).toHaveText('step 2 of 2');
  await expect(s.locator('.predict-answer')).toBeVisible();
  await swipe(page, cdp, on, 300);
  await expect(where).toHaveText('step 1 of 2');
  await swipe(page, cdp, on, 20, 300); // mostly down: a scroll, not a step
  await expect(where).toHaveText('step 1 of 2');
  expectClean(problems);
});

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, isMobile: true });

  /** Each handle's centre and the overlay it lies on (CSS px on screen), and the axis labels shown. */
  const layout = (page: Page) =>
    section(page, 'space-curve').evaluate((s) => {
      const o = s.querySelector('.panel-3d .panel-overlay')!.getBoundingClientRect();
      const centres = [...s.querySelectorAll('.panel-3d .handle')].map((h) => {
        const r = h.getBoundingClientRect();
        return [r.x + r.width / 2, r.y + r.height / 2] as const;
      });
      const labels = [...s.querySelectorAll<HTMLElement>('.panel-3d .world-label')]
        .filter((l) => !l.hidden)
        .map((l) => l.textContent);
      return { o: { x: o.x, y: o.y, w: o.width, h: o.height }, centres, labels };
    });

  test('space-curve: the 3-D view is square and fitted to the curve, handles a finger apart; on the projector the eye is the slide’s', async ({
    page,
    problems,
  }) => {
    await open(page, '#/space-curve', '?view=slides');
    await expect(page.locator('html')).toHaveClass(/\blayout-reflow\b/);
    const phone = await layout(page);
    expect(Math.abs(phone.o.w - phone.o.h), `view ${phone.o.w}×${phone.o.h}`).toBeLessThanOrEqual(1);
    expect(phone.centres).toHaveLength(6);
    const gaps: number[] = [];
    for (const [i, a] of phone.centres.entries()) {
      // inside the view, clear of its edges by more than a handle's radius
      expect(a[0] - phone.o.x, `p${i + 1} from the left`).toBeGreaterThan(10);
      expect(phone.o.x + phone.o.w - a[0], `p${i + 1} from the right`).toBeGreaterThan(10);
      expect(a[1] - phone.o.y, `p${i + 1} from the top`).toBeGreaterThan(10);
      expect(phone.o.y + phone.o.h - a[1], `p${i + 1} from the bottom`).toBeGreaterThan(10);
      for (const b of phone.centres.slice(i + 1)) gaps.push(Math.hypot(a[0] - b[0], a[1] - b[1]));
    }
    expect(Math.min(...gaps), 'closest two handles (CSS px)').toBeGreaterThanOrEqual(44);
    const xs = phone.centres.map((c) => c[0]);
    expect((Math.max(...xs) - Math.min(...xs)) / phone.o.w, 'the points span the view').toBeGreaterThan(0.5);
    expect(phone.labels.sort()).toEqual(['x', 'y', 'z']);

    // The projector layout: the camera is back at the slide's eye. Reference: three.js's own
    // projection of the default points from that eye, for the view's shape.
    await page.setViewportSize({ width: 1920, height: 1080 });
    await expect(page.locator('html')).not.toHaveClass(/\blayout-reflow\b/);
    await page.waitForTimeout(300);
    const proj = await layout(page);
    const camera = new PerspectiveCamera(40, proj.o.w / proj.o.h, 0.01, 100);
    camera.position.set(3.9, 2.5, 5.0);
    camera.lookAt(0, 0, 0);
    camera.updateMatrixWorld();
    const keys = [
      [-0.9, -0.6, -0.5],
      [-0.4, 0.5, 0.6],
      [0.2, -0.2, 0.7],
      [0.6, 0.7, -0.1],
      [0.1, -0.2, -0.8],
      [0.85, -0.5, -0.3],
    ];
    for (const [i, k] of keys.entries()) {
      const v = new Vector3(k[0], k[1], k[2]).project(camera);
      const c = proj.centres[i]!;
      expect(Math.abs((c[0] - proj.o.x) / proj.o.w - (v.x + 1) / 2), `p${i + 1} across`).toBeLessThan(2e-3);
      expect(Math.abs((c[1] - proj.o.y) / proj.o.h - (1 - v.y) / 2), `p${i + 1} down`).toBeLessThan(2e-3);
    }
    expectClean(problems);
  });
});
