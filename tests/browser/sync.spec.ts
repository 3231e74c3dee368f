import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import type { Page } from '@playwright/test';
import { currentSlide, expect, expectClean, open, openSpeaker, test } from './fixtures';

// The speaker view's channel, tried as the hostile sweep did: a second tab, two embeds on one
// course page, floods, unknown slides and presses in both windows at once.

let server: Server;
let deckURL = '';
test.beforeAll(async () => {
  // A course page on another origin with the README's snippet twice (no sandbox: the frames are
  // same-origin with the deck and with each other).
  server = createServer((req, res) => {
    res.setHeader('Content-Type', 'text/html');
    const src = `${deckURL}?embed#/lagrange-wiggle`;
    res.end(`<!doctype html><title>Week 3</title>
<iframe id="e1" src="${src}" width="960" height="540" title="one"></iframe>
<iframe id="e2" src="${src}" width="960" height="540" title="two"></iframe>`);
  });
  await new Promise<void>((r) => server.listen(0, 'localhost', r));
});
test.afterAll(() => server.close());

/** Both windows show the same slide, mounted, at the same step, with the same values. */
async function agreed(a: Page, b: Page): Promise<boolean> {
  const where = (p: Page): Promise<string> =>
    p.evaluate(() => {
      const d = (
        window as unknown as { __deck: { slide(): string | null; step(): number | null; params(): unknown } }
      ).__deck;
      return JSON.stringify([d.slide(), d.step(), d.params()]);
    });
  const [x, y] = await Promise.all([where(a), where(b)]);
  return x === y && !x.startsWith('[null');
}

test('only the speaker view and the window that opened it pair: a second tab, two embeds and a speaker view opened by hand stay apart', async ({
  context,
  baseURL,
  problems,
}) => {
  test.setTimeout(180_000);
  deckURL = baseURL!;
  const audience = await context.newPage();
  await open(audience, '#/keyframing');
  const speaker = await openSpeaker(audience);
  expect(new URL(speaker.url()).searchParams.get('pair')).toMatch(/^[A-Za-z0-9_-]{22}$/);
  const other = await context.newPage();
  await open(other, '#/keyframing');
  const course = await context.newPage();
  await course.goto(`http://localhost:${(server.address() as AddressInfo).port}/week3.html`);
  const e1 = course.frameLocator('#e1');
  const e2 = course.frameLocator('#e2');
  for (const f of [e1, e2])
    await expect(f.locator('html')).toHaveAttribute('data-ready', '1', { timeout: 30_000 });

  // The pair mirrors: → in the speaker view turns the audience window.
  await speaker.keyboard.press('ArrowRight');
  await expect.poll(() => currentSlide(audience)).not.toBe('keyframing');
  const there = await currentSlide(audience);
  expect(await currentSlide(speaker)).toBe(there);

  // One embed's degree and step change nothing in the other embed, the pair or the second tab.
  const slider = e1.locator('input[type=range]').first();
  await slider.focus();
  await slider.press('End');
  await slider.press('Tab');
  await course.keyboard.press('ArrowRight');
  await expect(e1.locator('input[type=range]').first()).toHaveValue('12');
  await course.waitForTimeout(300); // would-be messages have had many frames to arrive
  await expect(e2.locator('input[type=range]').first()).toHaveValue('8');
  expect(
    await e2
      .locator('html')
      .evaluate(() => (window as unknown as { __deck: { slide(): string } }).__deck.slide()),
  ).toBe('lagrange-wiggle');
  expect(await currentSlide(audience)).toBe(there);
  expect(await currentSlide(other)).toBe('keyframing');
  // And the second tab's own → moves neither window of the pair.
  await other.keyboard.press('ArrowRight');
  await other.waitForTimeout(300);
  expect(await currentSlide(audience)).toBe(there);
  expect(await currentSlide(speaker)).toBe(there);
  // A speaker view opened by hand (no key in its URL) pairs with nobody, and says so.
  await open(other, `#/${there}`, '?speaker');
  await expect(other.locator('.speaker-unpaired')).toContainText('Not paired');
  await other.keyboard.press('ArrowRight');
  await other.waitForTimeout(300);
  expect(await currentSlide(audience)).toBe(there);
  expectClean(problems);
});

test('a flood from the pair is applied at most once a frame, an unknown slide is ignored, → still works; → and ← at once converge', async ({
  context,
  problems,
}) => {
  test.setTimeout(180_000);
  const audience = await context.newPage();
  await open(audience, '#/keyframing');
  const speaker = await openSpeaker(audience);
  // Count the audience's slide changes and its frames while 2000 slide messages arrive.
  await audience.evaluate(() => {
    const w = window as unknown as { __mounts: number; __frames: number; __counting: boolean };
    w.__mounts = 0;
    w.__frames = 0;
    w.__counting = true;
    new MutationObserver(() => w.__mounts++).observe(document.documentElement, {
      attributes: true,
      attributeFilter: ['data-slide'],
    });
    const tick = (): void => {
      if (!w.__counting) return;
      w.__frames++;
      requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  await speaker.evaluate(() => {
    const key = new URLSearchParams(location.search).get('pair')!;
    const ch = new BroadcastChannel(`keyframing-deck/${key}`);
    const ids = ['title', 'keyframing', 'hermite', 'bezier'];
    for (let i = 0; i < 2000; i++)
      ch.postMessage({ type: 'slide', id: ids[i % 4], step: 0, sender: 'flood', key, seq: 1000 + i });
    ch.postMessage({ type: 'slide', id: 'hermite', step: 0, sender: 'flood', key, seq: 5000 });
    ch.postMessage({ type: 'slide', id: 'no-such-slide', step: 0, sender: 'flood', key, seq: 5001 });
    ch.close();
  });
  await expect.poll(() => currentSlide(audience), { timeout: 30_000 }).toBe('hermite');
  await audience.waitForTimeout(500);
  const counts = await audience.evaluate(() => {
    const w = window as unknown as { __mounts: number; __frames: number; __counting: boolean };
    w.__counting = false;
    return { mounts: w.__mounts, frames: w.__frames };
  });
  // Each slide change mounts a demo: at most one per frame, not 2000.
  expect(counts.mounts).toBeLessThanOrEqual(counts.frames + 1);
  expect(counts.mounts).toBeLessThan(200);
  expect(await currentSlide(audience)).toBe('hermite'); // the unknown slide sent nobody to slide 1
  await audience.keyboard.press('ArrowRight');
  await expect.poll(() => currentSlide(audience)).not.toBe('hermite');
  await expect.poll(() => currentSlide(speaker)).toBe(await currentSlide(audience));
  // → in one window and ← in the other at the same moment: both end on the same slide, step and
  // values. Agreement counts only once both have mounted it (two windows both still mounting
  // report null and null), and a loaded machine may take seconds to mount: a long poll, no wait.
  for (let i = 0; i < 3; i++) {
    await Promise.all([audience.keyboard.press('ArrowRight'), speaker.keyboard.press('ArrowLeft')]);
    await expect.poll(() => agreed(audience, speaker), { timeout: 30_000 }).toBe(true);
  }
  // → → on arrival: the second press shows a step of a slide still mounting; the other window
  // takes that step too.
  // (Pressed as soon as lagrange is mounted, while the next slide's demo is still being fetched.)
  await audience.evaluate(() =>
    (window as unknown as { __deck: { goTo(id: string): Promise<void> } }).__deck.goTo('lagrange'),
  );
  await audience.keyboard.press('ArrowRight');
  await audience.keyboard.press('ArrowRight');
  await expect.poll(() => agreed(audience, speaker), { timeout: 30_000 }).toBe(true);
  expect(
    await audience.evaluate(() => (window as unknown as { __deck: { step(): number | null } }).__deck.step()),
  ).toBe(1);
  expect(await currentSlide(speaker)).toBe('lagrange-wiggle');
  expectClean(problems);
});
