import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { drawsInside, expect, expectClean, glContexts, slideIds, test } from './fixtures';
import { noticeProblems } from './lib/notice-place';

// The study view (?view=study, deck/study/study.ts) in two page loads: a phone scrolled from top to
// bottom and back, and a deep link on a laptop screen.

interface StudyProbe {
  sections(): string[];
  mounted(): string[];
  reading(): string | null;
  stages(): number;
  log(): { mounts: number; unmounts: number };
  params(id: string): Record<string, unknown> | null;
  memory(): { geometries: number; textures: number };
  playing(id: string): boolean;
}
const study = <T>(page: Page, f: (s: StudyProbe) => T): Promise<T> =>
  page.evaluate(`(${f.toString()})(window.__study)`) as Promise<T>;

const AXE = readFileSync('node_modules/axe-core/axe.min.js', 'utf8');
/**
 * axe-core on the study page: its landmarks, headings, contents, notes and answer buttons. The slides'
 * own DOM inside each section (.study-body) is left out: slides.spec.ts runs axe on every slide.
 */
async function axePage(page: Page): Promise<string[]> {
  await page.evaluate(AXE);
  const r = (await page.evaluate(() =>
    (window as unknown as { axe: { run(c: unknown, o: unknown): Promise<unknown> } }).axe.run(
      { include: [['body']], exclude: [['.study-body']] },
      { resultTypes: ['violations'] },
    ),
  )) as { violations: { id: string; help: string; nodes: { target: string[] }[] }[] };
  return r.violations.map(
    (v) =>
      `${v.id}: ${v.help} at ${v.nodes
        .map((n) => n.target.join(' '))
        .slice(0, 3)
        .join(', ')}`,
  );
}

/** Every section whose demo area is on screen has its demo mounted (the chunks load asynchronously). */
async function settled(page: Page): Promise<void> {
  await page.waitForFunction(
    () => {
      const s = (window as unknown as { __study: StudyProbe }).__study;
      const on = [...document.querySelectorAll<HTMLElement>('.study-slide')].filter((el) => {
        const b = el.querySelector('.study-body')!.getBoundingClientRect();
        return b.bottom > 0 && b.top < window.innerHeight;
      });
      const mounted = new Set(s.mounted());
      return on.every((el) => mounted.has(el.dataset.slide!));
    },
    undefined,
    { timeout: 20_000, polling: 100 },
  );
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

/**
 * The tables of the mounted sections as a phone shows them: none scrolls sideways, an arc-length
 * table spans its column with every line shown (nothing cut off by its box, the lookup's highlighted
 * rows among them) and its numbers are at least 14 CSS px. Returns what reads badly.
 */
async function tableProblems(page: Page): Promise<{ seen: string[]; problems: string[] }> {
  return page.evaluate(() => {
    const out: string[] = [];
    const seen: string[] = [];
    for (const t of document.querySelectorAll<HTMLTableElement>('.study-body table')) {
      const id = t.closest<HTMLElement>('.study-slide')!.dataset.slide!;
      seen.push(id);
      if (t.scrollWidth > t.clientWidth + 1)
        out.push(`${id}: a table scrolls sideways (${t.scrollWidth} > ${t.clientWidth})`);
      if (!t.classList.contains('arc-table')) continue;
      const box = t.closest<HTMLElement>('.arc-table-box')!;
      const body = t.closest<HTMLElement>('.study-body')!;
      if (box.scrollHeight > box.clientHeight + 1)
        out.push(`${id}: the table box cuts the table off (${box.scrollHeight} > ${box.clientHeight})`);
      const tw = t.getBoundingClientRect().width;
      const bw = body.getBoundingClientRect().width;
      if (tw < 0.85 * bw)
        out.push(`${id}: the table is ${tw.toFixed(0)} px wide in a ${bw.toFixed(0)} px column`);
      const bottom = box.getBoundingClientRect().bottom;
      for (const tr of t.querySelectorAll<HTMLElement>('tbody tr:not([hidden])'))
        if (tr.getBoundingClientRect().bottom > bottom + 1)
          out.push(`${id}: row "${tr.textContent}" lies outside its box`);
      if (id === 'arc-length-lookup' && t.querySelectorAll('tr.is-focus').length < 2)
        out.push(`${id}: the bracketing rows are not shown`);
      const td = t.querySelector('td')!;
      const px =
        parseFloat(getComputedStyle(td).fontSize) *
        ((td as HTMLElement & { currentCSSZoom?: number }).currentCSSZoom ?? 1);
      if (px < 14) out.push(`${id}: table numbers at ${px.toFixed(1)} px`);
    }
    return { seen, problems: out };
  });
}

async function heapMiB(page: Page, cdp: { send(m: string): Promise<unknown> }): Promise<number> {
  for (let i = 0; i < 3; i++) await cdp.send('HeapProfiler.collectGarbage');
  const u = (await cdp.send('Runtime.getHeapUsage')) as { usedSize: number };
  return u.usedSize / 1048576;
}

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, hasTouch: true, isMobile: true });

  test('opens as the study view; scrolling through mounts and gives back demos, one WebGL context, heap back near baseline', async ({
    page,
    problems,
  }) => {
    test.setTimeout(240_000);
    // No view asked for: a phone gets the study view.
    await page.goto('./');
    await page.waitForSelector('html[data-ready="1"]', { timeout: 30_000 });
    await expect(page.locator('html')).toHaveClass(/\bstudy\b/);
    const ids = slideIds();
    // The lecture's 41 slides, and whatever the registry lists after them (the exercises).
    expect(ids.length).toBeGreaterThanOrEqual(41);
    expect(await study(page, (s) => s.sections())).toEqual(ids);
    await expect(page.locator('section.study-slide')).toHaveCount(ids.length);
    // One h1, the lecture's; the title slide's own h1 is not a heading here.
    await expect(page.locator('h1:not([role="none"])')).toHaveCount(1);
    await expect(page.locator('main section.study-slide > h2')).toHaveCount(ids.length);
    await expect(page.locator('nav[aria-label="Contents"] a[href^="#/"]')).toHaveCount(ids.length);
    await expect(page.locator('.study-switch')).toBeVisible();

    const cdp = await page.context().newCDPSession(page);
    const mem0 = await study(page, (s) => s.memory());
    const heap0 = await heapMiB(page, cdp);

    // Down the page a window at a time: what is on screen is mounted, what is far away is not.
    let most = 0;
    let drewHermite = false;
    let playedOnScreen = 0;
    const tables = new Set<string>();
    const tablesSeen = new Set<string>();
    // The page grows and shrinks as demos mount: go on until the window is at its end.
    for (let y = 0, end = false; !end; y += 1600) {
      end = await page.evaluate((y) => {
        window.scrollTo(0, y);
        return window.scrollY + window.innerHeight >= document.documentElement.scrollHeight - 1;
      }, y);
      await settled(page);
      const mounted = await study(page, (s) => s.mounted());
      most = Math.max(most, mounted.length);
      expect(await glContexts(page), `WebGL contexts at y = ${y}`).toBe(1);
      // A demo out of the window holds its clock; one in it plays (20 slides autoplay).
      const clocks = await page.evaluate(() => {
        const s = (window as unknown as { __study: StudyProbe }).__study;
        const off = (id: string): boolean => {
          const b = document
            .querySelector(`section[data-slide="${id}"] .study-body`)!
            .getBoundingClientRect();
          return b.bottom <= 0 || b.top >= window.innerHeight;
        };
        const m = s.mounted();
        return {
          offPlaying: m.filter((id) => off(id) && s.playing(id)),
          onPlaying: m.filter((id) => !off(id) && s.playing(id)),
        };
      });
      expect(clocks.offPlaying, `demos playing out of the window at y = ${y}`).toEqual([]);
      playedOnScreen += clocks.onPlaying.length;
      const tp = await tableProblems(page);
      tp.problems.forEach((p) => tables.add(p));
      tp.seen.forEach((id) => tablesSeen.add(id));
      if (!drewHermite && mounted.includes('hermite')) {
        const view = page.locator('section[data-slide="hermite"] .panel-view').first();
        if (await view.isVisible()) {
          await view.scrollIntoViewIfNeeded();
          await settled(page);
          expect(await drawsInside(page, view), 'hermite draws in the study view').toBe(true);
          drewHermite = true;
        }
      }
    }
    expect(drewHermite).toBe(true);
    expect([...tablesSeen].sort(), 'the tables looked at').toEqual([
      'arc-length-lookup',
      'arc-length-table',
      'curves-summary',
      'sine-vs-parabolic',
    ]);
    expect([...tables], 'tables on a phone').toEqual([]);
    expect(playedOnScreen, 'autoplaying demos play while on screen').toBeGreaterThan(5);
    const down = await study(page, (s) => ({ log: s.log(), mounted: s.mounted(), stages: s.stages() }));
    expect(down.mounted, 'at the bottom').toContain(ids.at(-1));
    expect(down.mounted, 'at the bottom').not.toContain('title');
    expect(down.stages).toBe(down.mounted.length);
    expect(down.log.mounts).toBeGreaterThanOrEqual(ids.length);
    expect(down.log.unmounts, 'demos given back on the way down').toBeGreaterThanOrEqual(30);
    expect(most, 'demos mounted at once').toBeLessThanOrEqual(8);

    // Back to the top: the far demos are given back, the GPU resources and the heap with them.
    await page.evaluate(() => window.scrollTo(0, 0));
    await settled(page);
    await page.waitForFunction(
      (last) => !(window as unknown as { __study: StudyProbe }).__study.mounted().includes(last),
      ids.at(-1)!,
    );
    const mem1 = await study(page, (s) => s.memory());
    expect(mem1.geometries, 'geometries back at the top').toBeLessThanOrEqual(mem0.geometries);
    expect(mem1.textures, 'textures back at the top').toBeLessThanOrEqual(mem0.textures);
    const heap1 = await heapMiB(page, cdp);
    test.info().annotations.push({
      type: 'figures',
      description: `heap ${heap0.toFixed(2)} → ${heap1.toFixed(2)} MiB; at most ${most} demos mounted; ${down.log.mounts} mounts, ${down.log.unmounts} unmounts on the way down`,
    });
    console.log(test.info().annotations.at(-1)!.description);
    // Within 8 MiB of the page before scrolling; the demos' code, fetched on the way, stays.
    expect(heap1 - heap0, `heap ${heap0.toFixed(1)} → ${heap1.toFixed(1)} MiB`).toBeLessThan(8);
    expect(await glContexts(page)).toBe(1);
    expect(await page.locator('canvas.gl-canvas').count()).toBe(1);
    expectClean(problems);
  });
});

test('a deep link lands on its section with its state; the address follows the reading; answers open on a click; axe passes', async ({
  page,
  problems,
}) => {
  test.setTimeout(120_000);
  await page.setViewportSize({ width: 1366, height: 768 });
  // A mistyped id on arrival: the page says so, with the nearest id as a link (as the deck does).
  await page.goto('./?view=study#/hermit');
  await expect(page.locator('.unknown-slide')).toHaveText(
    "No slide named 'hermit'. Did you mean 'hermite'? Showing the whole lecture from the start.×",
  );
  // At the top of the page, above the lecture's title, in the flow: seen at once, covering nothing.
  await expect(page.locator('.unknown-slide')).toBeInViewport();
  expect(await noticeProblems(page, '.study-title')).toEqual([]);
  const fetched: string[] = [];
  page.on('request', (r) => fetched.push(r.url()));
  await page.goto('./?view=study#/hermite?component=y');
  await page.waitForSelector('html[data-ready="1"]', { timeout: 30_000 });
  // one page, no slides to turn: neither reveal.js nor its stylesheet (deck/present/runtime.ts)
  expect(
    fetched.filter((u) => /reveal/i.test(u)),
    'reveal fetched by the study view',
  ).toEqual([]);
  expect(await page.locator('style[data-reveal-css]').count()).toBe(0);
  const hermite = page.locator('section[data-slide="hermite"]');
  const top = (await hermite.boundingBox())!.y;
  expect(Math.abs(top), 'the section is at the top of the window').toBeLessThan(40);
  expect(await study(page, (s) => s.reading())).toBe('hermite');
  // The link's state reached the demo: its state and its control.
  // (its demo mounts once its chunks have arrived, which under load can be after the page is ready)
  await expect.poll(async () => (await study(page, (s) => s.params('hermite')))?.component).toBe('y');
  await expect(hermite.locator('input[type="radio"][value="y"]')).toBeChecked();
  expect(await page.evaluate(() => location.hash)).toBe('#/hermite?component=y');
  await expect(page.locator('.study-switch')).toHaveAttribute(
    'href',
    /\?view=slides#\/hermite\?component=y$/,
  );

  // The question for the class: its answer hidden until the button is pressed (mouse, then keyboard).
  const q = hermite.locator('.study-question').first();
  const button = q.locator('button.study-reveal');
  const answer = q.locator('.study-answer');
  await expect(answer).toBeHidden();
  await button.click();
  await expect(answer).toBeVisible();
  await expect(button).toHaveAttribute('aria-expanded', 'true');
  await button.focus();
  await page.keyboard.press('Enter');
  await expect(answer).toBeHidden();
  await page.keyboard.press('Space');
  await expect(answer).toBeVisible();

  // Reading on: the address follows by replacing, never pushing.
  const entries = await page.evaluate(() => history.length);
  // (Scrolled there twice: the demos mounting around it on the first arrival change the heights above.)
  const bezier = page.locator('section[data-slide="bezier"]');
  await bezier.evaluate((el) => el.scrollIntoView({ block: 'start' }));
  await settled(page);
  await bezier.evaluate((el) => el.scrollIntoView({ block: 'start' }));
  await page.waitForFunction(() => location.hash === '#/bezier');
  expect(await page.evaluate(() => history.length)).toBe(entries);
  await expect.poll(() => study(page, (s) => s.reading())).toBe('bezier');

  // A link inside the page (the contents) to a section with a state: it goes there with that state.
  await page.evaluate(() => (location.hash = '#/hermite?component=x'));
  await page.waitForFunction(
    () => (window as unknown as { __study: StudyProbe }).__study.params('hermite')?.component === 'x',
  );
  await expect
    .poll(async () => Math.abs((await hermite.boundingBox())!.y), { timeout: 10_000 })
    .toBeLessThan(40);
  await expect(hermite.locator('h2')).toBeFocused();
  // A change in the section being read is written back to the address, as the deck does.
  await hermite.locator('input[type="radio"][value="y"]').check();
  await page.waitForFunction(() => location.hash === '#/hermite?component=y');
  await expect(page.locator('.study-switch')).toHaveAttribute(
    'href',
    /\?view=slides#\/hermite\?component=y$/,
  );

  // An id typed into the address bar: the notice, its link goes there without a history entry.
  await page.evaluate(() => (location.hash = '#/bezeir'));
  const notice = page.locator('.unknown-slide');
  await expect(notice).toHaveText("No slide named 'bezeir'. Did you mean 'bezier'?×");
  await expect(notice).toBeInViewport();
  // In the column before the section being read, which it pushes down: it covers nothing.
  expect(await noticeProblems(page, '.unknown-slide + section.study-slide')).toEqual([]);
  await settled(page);
  expect(await axePage(page), 'axe on the study page, the notice shown').toEqual([]);
  const before = await page.evaluate(() => history.length);
  await notice.getByRole('link', { name: "'bezier'" }).click();
  await expect.poll(() => study(page, (s) => s.reading())).toBe('bezier');
  await expect(notice).toHaveCount(0);
  expect(await page.evaluate(() => history.length)).toBe(before);
  expect(await glContexts(page)).toBe(1);

  // The exercises' index is a section of its own, and its links go to the exercises within the page.
  await page.evaluate(() => (location.hash = '#/exercises'));
  const index = page.locator('section[data-slide="exercises"]');
  await expect(index.locator('li[data-exercise]')).toHaveCount(13);
  await index.locator('li[data-exercise="continuity-c2"] a').click();
  await expect.poll(() => study(page, (s) => s.reading())).toBe('continuity');
  await expect(
    page.locator('section[data-slide="continuity"] .exercise[data-exercise="continuity-c2"]'),
  ).toHaveCount(1);
  expectClean(problems);
});
