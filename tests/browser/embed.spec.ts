import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { expect, open, test } from './fixtures';
import { noticeProblems } from './lib/notice-place';

// A course page served from another origin on this machine (Chromium does not let a public page
// frame a local address, so the parent is a real local server too).
let server: Server;
let frameSrc = '';
test.beforeAll(async () => {
  server = createServer((req, res) => {
    res.setHeader('Content-Type', 'text/html');
    res.end(`<!doctype html><title>Week 3</title>
<script>window.received = []; addEventListener('message', (e) => window.received.push(String(e.data)));</script>
<iframe id="f" src="${frameSrc}" sandbox="allow-scripts" width="960" height="540" title="keyframing"></iframe>`);
  });
  await new Promise<void>((r) => server.listen(0, 'localhost', r));
});
test.afterAll(() => server.close());

/** The course page, embedding one slide the strictest way: scripts only. */
async function coursePage(page: import('@playwright/test').Page, src: string): Promise<void> {
  frameSrc = src;
  await page.goto(`http://localhost:${(server.address() as AddressInfo).port}/week3.html`);
}

test('the deck works in a cross-origin iframe sandboxed to allow-scripts only (no storage)', async ({
  page,
  baseURL,
  problems,
}) => {
  await coursePage(page, `${baseURL}?embed#/keyframing?inbetweens=5`);
  const frame = page.frameLocator('#f');
  await expect(frame.locator('section[data-slide="keyframing"]')).toBeVisible({ timeout: 30_000 });
  await expect(frame.locator('html')).toHaveAttribute('data-ready', '1');
  await expect(frame.locator('.demo-side input[type=range]').first()).toHaveValue('5');
  await expect(frame.locator('a.open-full:not(.open-study)')).toHaveText('open in the full lecture');
  // Theme switch writes to storage, which throws here: nothing may break.
  await frame
    .locator('.panel-view')
    .first()
    .click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('d');
  await expect(frame.locator('html')).toHaveAttribute('data-theme', 'dark');
  await page.keyboard.press('ArrowRight'); // one slide only: nowhere to go, and no error
  expect(problems.console).toEqual([]);
});

test('messages from the parent page are ignored, and the deck posts nothing out', async ({
  page,
  baseURL,
  problems,
}) => {
  await coursePage(page, `${baseURL}?embed#/keyframing`);
  const frame = page.frameLocator('#f');
  await expect(frame.locator('html')).toHaveAttribute('data-ready', '1', { timeout: 30_000 });
  const before = await frame.locator('.demo-side input[type=range]').first().inputValue();
  await page.evaluate(() => {
    const w = (document.getElementById('f') as HTMLIFrameElement).contentWindow!;
    // reveal's postMessage API (off: it checks no origin), and look-alikes of our own messages.
    for (const m of [
      JSON.stringify({ method: 'slide', args: [0] }),
      JSON.stringify({ method: 'toggleOverview' }),
      { type: 'params', id: 'keyframing', values: { inbetweens: 11 }, sender: 'x' },
      { type: 'slide', id: 'title', step: 0, sender: 'x' },
      '__proto__',
    ])
      w.postMessage(m, '*');
  });
  await page.waitForTimeout(500);
  await expect(frame.locator('section[data-slide="keyframing"]')).toBeVisible();
  expect(await frame.locator('.demo-side input[type=range]').first().inputValue()).toBe(before);
  await expect(frame.locator('.reveal.overview')).toHaveCount(0);
  expect(await page.evaluate(() => (window as unknown as { received: string[] }).received)).toEqual([]);
  expect(problems.console).toEqual([]);
});

test("an embed with a mistyped or missing id says so, and never adds to the course page's history", async ({
  page,
  baseURL,
  problems,
}) => {
  await coursePage(page, `${baseURL}?embed#/lagrange-wigle`);
  const frame = page.frameLocator('#f');
  await expect(frame.locator('html')).toHaveAttribute('data-ready', '1', { timeout: 30_000 });
  const before = await page.evaluate(() => history.length);
  const notice = frame.locator('.unknown-slide');
  await expect(notice).toContainText("No slide named 'lagrange-wigle'. Did you mean 'lagrange-wiggle'?");
  await expect(notice).toBeVisible();
  // A band above the slide's column: it covers nothing; its link and button are touch-sized.
  const deck = (await (await page.$('#f'))!.contentFrame())!;
  expect(await noticeProblems(deck, '.reveal .slides > section.present')).toEqual([]);
  await notice.getByRole('link', { name: "'lagrange-wiggle'" }).click();
  await expect(frame.locator('section[data-slide="lagrange-wiggle"]')).toBeVisible({ timeout: 30_000 });
  await expect(frame.locator('html')).toHaveAttribute('data-ready', '1');
  await expect(frame.locator('.unknown-slide')).toHaveCount(0);
  expect(await page.evaluate(() => history.length)).toBe(before);
  // No id at all.
  await coursePage(page, `${baseURL}?embed`);
  await expect(frame.locator('html')).toHaveAttribute('data-ready', '1', { timeout: 30_000 });
  await expect(frame.locator('.unknown-slide')).toContainText(
    'This address names no slide (add #/ and a slide id).',
  );
  const now = await page.evaluate(() => history.length);
  await page.waitForTimeout(300);
  expect(await page.evaluate(() => history.length)).toBe(now);
  expect(problems.console).toEqual([]);
});

test('a narrow embed of each matrix slide, stepped through its product and its options, never fetches KaTeX', async ({
  page,
  problems,
}) => {
  test.setTimeout(90_000);
  // The reflowing layout stretches the tagged matrices' rows (touch-sized entries): other frames
  // than the projector's, which the recorder typesets for the course column (760 px) and a phone (360 px).
  for (const [id, width, height] of [
    ['bezier', 760, 430],
    ['catmull-rom-matrix', 360, 640],
    ['hermite-matrix', 760, 430],
  ] as const) {
    await page.setViewportSize({ width, height });
    await page.goto('about:blank');
    await open(page, `#/${id}`, '?embed');
    await expect(page.locator('html')).toHaveClass(/layout-reflow/);
    const r = await page.evaluate(async (id) => {
      const d = (
        window as unknown as {
          __deck: {
            typeset(): Promise<void>;
            formulas(): { stretch: number }[];
            spec(): Record<string, { kind: string; options?: string[] }>;
          };
        }
      ).__deck;
      const settle = async (): Promise<void> => {
        await new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r)));
        await d.typeset();
      };
      const stretched = d.formulas().some((f) => f.stretch !== 1);
      // every entry of the product, one button press at a time
      const next = document.querySelector<HTMLButtonElement>('[aria-label^="next entry of"]');
      let entries = 0;
      if (next) {
        document.querySelector<HTMLButtonElement>('[aria-label^="clear "]')!.click();
        await settle();
        for (; entries < 16; entries++) {
          next.click();
          await settle();
        }
      }
      // every option of the slide's choices and switches, through the permalink
      for (const [key, f] of Object.entries(d.spec())) {
        const values = f.kind === 'bool' ? ['0', '1'] : f.kind === 'enum' ? f.options! : [];
        for (const v of values) {
          history.replaceState(null, '', `#/${id}?${key}=${encodeURIComponent(v)}`);
          window.dispatchEvent(new PopStateEvent('popstate'));
          await settle();
        }
      }
      const katex = performance
        .getEntriesByType('resource')
        .filter((e) => /\/katex-[^/]*\.js$/.test(e.name)).length;
      return { stretched, entries, katex };
    }, id);
    expect(r, `${id} at ${width} px`).toEqual({
      stretched: true,
      entries: id === 'hermite-matrix' ? 0 : 16,
      katex: 0,
    });
  }
  expect(problems.console).toEqual([]);
});
