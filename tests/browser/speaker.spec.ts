import { expect, expectClean, open, openSpeaker, section, test } from './fixtures';
import type { Page } from '@playwright/test';

/** What the clock bar of `id` shows: its time, whether it plays, its loop and speed. */
async function clockShown(
  page: Page,
  id: string,
): Promise<{ t: string; playing: boolean; loop: boolean; speed: string }> {
  const bar = section(page, id).locator('.clock-bar').first();
  return {
    t: (await bar.locator('.clock-value').textContent()) ?? '',
    playing: (await bar.locator('.clock-play').getAttribute('aria-label')) === 'Pause (K)',
    loop: await bar.locator('.clock-loop input').isChecked(),
    speed: await bar.locator('.clock-speed').inputValue(),
  };
}

interface ClockAt {
  phase: number;
  wall: number;
  cycle: number;
  speed: number;
  playing: boolean;
}
const clockAt = (page: Page): Promise<ClockAt> =>
  page.evaluate(() => (window as unknown as { __deck: { clock(): ClockAt } }).__deck.clock());

test('the speaker view and the projector keep every clock in lockstep, both ways; the next slide is a picture beside notes that scroll', async ({
  context,
  problems,
}) => {
  test.setTimeout(120_000);
  const audience = await context.newPage();
  await open(audience, '#/now-what');
  const speaker = await openSpeaker(audience); // S: the pair's key travels in the popup's URL

  // Paused at t = 0.85 in the speaker view: the projector shows t = 0.85, paused.
  const bar = section(speaker, 'now-what').locator('.clock-bar');
  await bar.locator('.clock-scrub').fill('0.85');
  await expect.poll(() => clockShown(speaker, 'now-what')).toMatchObject({ t: 't = 0.85', playing: false });
  await expect.poll(() => clockShown(audience, 'now-what')).toMatchObject({ t: 't = 0.85', playing: false });

  // The other way: speed, loop and play from the projector.
  const abar = section(audience, 'now-what').locator('.clock-bar');
  await abar.locator('.clock-speed').selectOption('2');
  await abar.locator('.clock-loop input').uncheck();
  await expect
    .poll(() => clockShown(speaker, 'now-what'))
    .toMatchObject({ speed: '2', loop: false, playing: false, t: 't = 0.85' });
  await abar.locator('.clock-play').click();
  await expect.poll(async () => (await clockShown(speaker, 'now-what')).playing).toBe(true);
  // K pauses in the speaker view; both stop at the same t.
  await speaker.locator('body').press('k');
  await expect.poll(async () => (await clockShown(audience, 'now-what')).playing).toBe(false);
  const a = await clockShown(audience, 'now-what');
  await expect.poll(() => clockShown(speaker, 'now-what')).toEqual(a);
  // Scrubbing by the moving object (kit/scrub.ts) is the clock's seek too: End on it in the speaker view.
  await section(speaker, 'now-what')
    .getByRole('slider', { name: /constant speed object/i })
    .press('End');
  await expect.poll(() => clockShown(audience, 'now-what')).toMatchObject({ t: 't = 1.00', playing: false });

  // Both play for a few seconds: t agrees within one frame (16.7 ms of clock time at speed 1),
  // measured by carrying each window's last frame forward to one shared wall time.
  await abar.locator('.clock-speed').selectOption('1');
  await abar.locator('.clock-loop input').check();
  await abar.locator('.clock-play').click();
  await expect.poll(async () => (await clockShown(speaker, 'now-what')).playing).toBe(true);
  let worst = 0;
  for (let i = 0; i < 8; i++) {
    await audience.waitForTimeout(400);
    const [x, y] = await Promise.all([clockAt(audience), clockAt(speaker)]);
    expect(x.playing && y.playing && x.speed === 1 && y.speed === 1).toBe(true);
    const w = Math.max(x.wall, y.wall);
    const at = (c: ClockAt): number => (c.phase + ((w - c.wall) / 1000) * c.speed) % c.cycle;
    const d = Math.abs(at(x) - at(y));
    worst = Math.max(worst, Math.min(d, x.cycle - d));
  }
  expect(worst, 'the two clocks apart, in seconds of clock time').toBeLessThanOrEqual(1 / 60);
  await audience.locator('body').press('k');

  // The next slide is shown as a picture (its panels' pictures in a scaled copy), under notes that scroll.
  const next = speaker.locator('.speaker-next-view');
  await expect(next).toBeVisible();
  await expect(next.locator('img.panel-snapshot').first()).toBeVisible();
  const boxes = await speaker.evaluate(() => {
    const r = (s: string): DOMRect => document.querySelector(s)!.getBoundingClientRect();
    const notes = document.querySelector<HTMLElement>('.speaker-notes-box')!;
    return {
      notes: r('.speaker-notes-box').toJSON() as DOMRect,
      next: r('.speaker-next-view').toJSON() as DOMRect,
      panel: r('.speaker-panel').toJSON() as DOMRect,
      scrolls: getComputedStyle(notes).overflowY,
    };
  });
  expect(boxes.notes.bottom).toBeLessThanOrEqual(boxes.next.top);
  expect(boxes.next.bottom).toBeLessThanOrEqual(boxes.panel.bottom + 0.5);
  expect(boxes.next.height).toBeGreaterThan(100);
  expect(boxes.scrolls).toBe('auto');

  // A wide slide next (catmull-rom-matrix lays its body out as a column, wider than the panel):
  // fitted whole, nothing clipped; a theme change draws the picture again in the new colours.
  await audience.evaluate(() =>
    (window as unknown as { __deck: { goTo(id: string): Promise<void> } }).__deck.goTo('catmull-rom'),
  );
  const frame = speaker.locator('.speaker-next-frame[data-slide="catmull-rom-matrix"]');
  await expect(frame.locator('img.panel-snapshot').first()).toBeVisible({ timeout: 30_000 });
  const fit = await speaker.evaluate(() => {
    const f = document.querySelector<HTMLElement>('.speaker-next-frame')!;
    const v = document.querySelector('.speaker-next-view')!.getBoundingClientRect();
    const r = f.getBoundingClientRect();
    return {
      inside:
        r.left >= v.left - 0.5 &&
        r.right <= v.right + 0.5 &&
        r.top >= v.top - 0.5 &&
        r.bottom <= v.bottom + 0.5,
      clipped: f.scrollWidth > f.offsetWidth || f.scrollHeight > f.offsetHeight,
      column: getComputedStyle(f.querySelector('.slide-body')!).flexDirection,
    };
  });
  expect(fit).toEqual({ inside: true, clipped: false, column: 'column' });
  const before = await frame.locator('img.panel-snapshot').first().getAttribute('src');
  await speaker.locator('body').press('d');
  await expect
    .poll(() => frame.locator('img.panel-snapshot').first().getAttribute('src'), { timeout: 30_000 })
    .not.toBe(before);
  expectClean(problems);
});
