import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import type { Browser, Frame, Page } from '@playwright/test';
import { expect, slideIds, test } from './fixtures';
import { measureSlide, type SlideMeasure } from './lib/screen-measure';

/**
 * Every slide on every kind of screen (issue 14): phone, tablets, laptop, projector, and embedded
 * in a narrow course page. One page per screen, `__deck.goTo` from slide to slide, one in-page
 * measurement per slide (lib/screen-measure.ts); a failure lists every slide, element and size.
 */
// SWEEP_SLIDES=hermite-matrix,space-curve measures only those slides (to work on a finding).
const only = process.env.SWEEP_SLIDES?.split(',').filter(Boolean);
const ids = slideIds().filter((id) => !only?.length || only.includes(id));

const SCREENS = [
  { size: '390x844', width: 390, height: 844, dpr: 3, touch: true, layout: 'reflow' },
  { size: '768x1024', width: 768, height: 1024, dpr: 1, touch: false, layout: 'reflow' },
  { size: '1024x768', width: 1024, height: 768, dpr: 1, touch: false, layout: 'reflow' },
  { size: '1366x768', width: 1366, height: 768, dpr: 1, touch: false, layout: 'projector' },
  { size: '1920x1080', width: 1920, height: 1080, dpr: 1, touch: false, layout: 'projector' },
] as const;

/** A new page of `browser` the size of the screen, its console errors collected. */
async function screenPage(
  browser: Browser,
  s: { width: number; height: number; dpr: number; touch: boolean },
): Promise<{ page: Page; errors: string[] }> {
  const context = await browser.newContext({
    viewport: { width: s.width, height: s.height },
    deviceScaleFactor: s.dpr,
    hasTouch: s.touch,
    isMobile: s.touch,
  });
  const page = await context.newPage();
  const errors: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  page.on('pageerror', (e) => errors.push(e.message));
  return { page, errors };
}

function report(all: SlideMeasure[]): string {
  const bodies = all.map((m) => m.minBody.px).filter(Number.isFinite);
  const smalls = all.map((m) => m.minSmall.px).filter(Number.isFinite);
  return `smallest body ${Math.min(...bodies).toFixed(1)}, smallest other text ${Math.min(...smalls).toFixed(1)}, ${all.reduce((n, m) => n + m.controls, 0)} controls`;
}

// Both languages: the zh-TW deck (?lang=zh-TW) keeps every layout guarantee of the English one.
for (const lang of ['en', 'zh-TW'] as const)
  for (const s of SCREENS) {
    test(`every slide at ${s.size}${lang === 'en' ? '' : ` in ${lang}`}: readable, nothing covered, every control reachable, demos draw`, async ({
      browser,
      baseURL,
    }) => {
      test.setTimeout(240_000);
      const { page, errors } = await screenPage(browser, s);
      // The slides, also on the phone (whose default is the study view, tested on its own).
      await page.goto(`${baseURL}?view=slides${lang === 'en' ? '' : `&lang=${lang}`}#/${ids[0]}`);
      await page.waitForSelector('html[data-ready="1"]', { timeout: 30_000 });
      const all: SlideMeasure[] = [];
      for (const id of ids) {
        await page.evaluate(
          (id) => (window as unknown as { __deck: { goTo(id: string): Promise<void> } }).__deck.goTo(id),
          id,
        );
        const t0 = Date.now();
        const m = await page.evaluate(measureSlide, { size: s.size, touch: s.touch });
        if (process.env.SWEEP_TIMES)
          console.log(`${s.size} ${id}: ${Date.now() - t0} ms ${m.times?.join(' ')}`);
        expect(m.id, `${s.size}: slide shown`).toBe(id);
        expect(m.layout, `${s.size} ${id}: layout`).toBe(s.layout);
        all.push(m);
      }
      test.info().annotations.push({ type: s.size, description: report(all) });
      console.log(`${s.size}: ${report(all)}`);
      expect(all.flatMap((m) => m.problems)).toEqual([]);
      expect(errors, `${s.size}: console errors`).toEqual([]);
      await page.context().close();
    });
  }

// ---- embeds in a course page of another origin (localhost here; the deck is on 127.0.0.1)

let server: Server;
test.beforeAll(async () => {
  server = createServer((req, res) => {
    const q = new URL(req.url ?? '/', 'http://localhost').searchParams;
    res.setHeader('Content-Type', 'text/html');
    res.end(`<!doctype html><title>Week 3</title><style>body{margin:0}iframe{border:0;display:block}</style>
<script>window.heights = []; addEventListener('message', (e) => { if (e.data && e.data.type === 'keyframing:height') window.heights.push([e.origin, e.data.height]); });</script>
<iframe id="f" src="${q.get('src') ?? ''}" width="${Number(q.get('w'))}" height="${Number(q.get('h'))}" title="keyframing" allow="fullscreen"></iframe>`);
  });
  await new Promise<void>((r) => server.listen(0, 'localhost', r));
});
test.afterAll(() => server.close());
const hostUrl = (src: string, w: number, h: number): string =>
  `http://localhost:${(server.address() as AddressInfo).port}/week3.html?w=${w}&h=${h}&src=${encodeURIComponent(src)}`;

async function deckFrame(page: Page): Promise<Frame> {
  const handle = await page.waitForSelector('#f');
  const frame = (await handle.contentFrame())!;
  await frame.waitForSelector('html[data-ready="1"]', { timeout: 30_000 });
  return frame;
}

/**
 * Each slide is loaded once (an embed holds one slide) in a 760x428 frame, the course column, and
 * measured; then the course page narrows the frame to 360x640, a phone, and it is measured again:
 * the layout is decided afresh on a resize.
 */
for (const lang of ['en', 'zh-TW'] as const)
  test(`every slide embedded in a course page of another origin, 760x428 then 360x640${lang === 'en' ? '' : ` in ${lang}`}: reflows and reads`, async ({
    browser,
    baseURL,
  }) => {
    test.setTimeout(600_000);
    const { page, errors } = await screenPage(browser, { width: 800, height: 680, dpr: 1, touch: false });
    const all: SlideMeasure[] = [];
    for (const id of ids) {
      const t0 = Date.now();
      await page.goto(hostUrl(`${baseURL}?embed${lang === 'en' ? '' : `&lang=${lang}`}#/${id}`, 760, 428));
      const frame = await deckFrame(page);
      const t1 = Date.now();
      for (const e of [
        { size: 'embed 760x428', width: 760, height: 428 },
        { size: 'embed 360x640', width: 360, height: 640 },
      ]) {
        await page.evaluate(
          ([w, h]) => {
            const f = document.getElementById('f') as HTMLIFrameElement;
            f.width = String(w);
            f.height = String(h);
          },
          [e.width, e.height] as const,
        );
        await frame.waitForFunction(([w, h]) => innerWidth === w && innerHeight === h, [
          e.width,
          e.height,
        ] as const);
        const m = await frame.evaluate(measureSlide, { size: e.size, touch: false });
        expect(m.id, `${e.size}: slide shown`).toBe(id);
        expect(m.layout, `${e.size} ${id}: layout`).toBe('reflow');
        all.push(m);
      }
      if (process.env.SWEEP_TIMES)
        console.log(`embed ${id}: load ${t1 - t0} ms, measure ${Date.now() - t1} ms`);
    }
    console.log(`embeds: ${report(all)}`);
    expect(all.flatMap((m) => m.problems)).toEqual([]);
    expect(errors, 'embeds: console errors').toEqual([]);
    await page.context().close();
  });

test('?embed&resize=<origin> posts the column height to exactly that origin, and to no other', async ({
  page,
  baseURL,
  problems,
}) => {
  const host = `http://localhost:${(server.address() as AddressInfo).port}`;
  const deckOrigin = new URL(baseURL!).origin;
  // A stepped slide: revealing its answer makes the column taller, and the page hears it.
  await page.goto(
    hostUrl(`${baseURL}?embed&resize=${encodeURIComponent(host)}#/interpolation-problem`, 760, 428),
  );
  const frame = await deckFrame(page);
  const heights = (): Promise<[string, number][]> =>
    page.evaluate(() => (window as unknown as { heights: [string, number][] }).heights);
  await expect.poll(async () => (await heights()).length).toBeGreaterThan(0);
  const column = (): Promise<number> =>
    frame.evaluate(() =>
      Math.ceil(document.querySelector('.reveal .slides > section.present')!.getBoundingClientRect().height),
    );
  await expect.poll(async () => (await heights()).at(-1)?.[1]).toBe(await column());
  expect((await heights()).every(([o]) => o === deckOrigin)).toBe(true);
  expect(await column()).toBeGreaterThan(428); // the reflowed column is taller than the 16:9 frame
  const before = await column();
  await frame.getByRole('button', { name: 'Next step' }).click();
  await expect.poll(column).toBeGreaterThan(before);
  await expect.poll(async () => (await heights()).at(-1)?.[1]).toBe(await column());
  await frame.getByRole('button', { name: 'Back one step' }).click();
  await expect.poll(async () => (await heights()).at(-1)?.[1]).toBe(before);

  // The same frame told to report to another origin: the course page hears nothing.
  await page.goto(
    hostUrl(
      `${baseURL}?embed&resize=${encodeURIComponent('https://elsewhere.example')}#/interpolation-problem`,
      760,
      428,
    ),
  );
  await deckFrame(page);
  await page.waitForTimeout(500);
  expect(await heights()).toEqual([]);
  expect(problems.console).toEqual([]);
});
