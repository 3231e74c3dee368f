import { expect, expectClean, glContexts, slideIds, test } from './fixtures';
import { pdfPages } from './lib/pdf-pages';

const ids = slideIds();

test('?print-pdf prints one PDF page per slide, each demo a picture at its own aspect, controls as text', async ({
  page,
  problems,
}) => {
  test.setTimeout(300_000);
  await page.goto('./?print-pdf#/title');
  await page.waitForSelector('html[data-print-ready="1"]', { timeout: 280_000 });
  await expect(page.locator('.pdf-page')).toHaveCount(ids.length);

  // On the page: every panel holds a picture; handles stay as marks (not focusable); no control is left.
  const dom = await page.evaluate(() => {
    const views = [...document.querySelectorAll<HTMLElement>('.panel-view')];
    return {
      panels: views.length,
      blank: views.filter(
        (v) => (v.querySelector<HTMLImageElement>('img.panel-snapshot')?.src.length ?? 0) < 2000,
      ).length,
      handles: document.querySelectorAll('.slides .handle').length,
      focusableHandles: document.querySelectorAll('.slides .handle[tabindex]').length,
      controls:
        document.querySelectorAll('.slides input, .slides select, .slides textarea').length +
        [...document.querySelectorAll<HTMLButtonElement>('.slides button')].filter(
          (b) => b.textContent?.trim() || b.tabIndex >= 0,
        ).length,
      // The largest panel of each slide, as drawn (CSS px), in page order.
      largest: [...document.querySelectorAll<HTMLElement>('.pdf-page')].map((p) => {
        const boxes = [...p.querySelectorAll<HTMLElement>('.panel-view')].map(
          (v) => [v.clientWidth, v.clientHeight] as const,
        );
        return boxes.sort((a, b) => b[0] * b[1] - a[0] * a[1])[0] ?? [0, 0];
      }),
      sliderText:
        document.querySelector('section[data-slide="keyframing"] .control-slider')?.textContent ?? '',
      clockText: document.querySelector('section[data-slide="now-what"] .print-value')?.textContent ?? '',
    };
  });
  expect(dom.panels).toBeGreaterThanOrEqual(ids.length);
  expect(dom.blank).toBe(0);
  expect(dom.handles).toBeGreaterThan(50);
  expect(dom.focusableHandles).toBe(0);
  expect(dom.controls).toBe(0);
  expect(dom.sliderText).toMatch(/In-betweens per interval\s*3/);
  expect(dom.clockText).toBe('t = 0.40');
  expect(await glContexts(page)).toBe(1);

  // On paper: Chromium's PDF has a page per slide, and each page draws its demo's picture, not blank,
  // at the aspect of the panel on screen (not squashed into a strip).
  const pages = pdfPages(await page.pdf({ preferCSSPageSize: true, printBackground: true }));
  expect(pages).toHaveLength(ids.length);
  pages.forEach((images, i) => {
    const where = `page ${i + 1} (${ids[i]})`;
    const big = [...images].sort((a, b) => b.width * b.height - a.width * a.height)[0];
    expect(big, where).toBeDefined();
    expect(big!.varied, `${where}: its largest picture is blank`).toBeGreaterThan(0.003);
    // A picture, not a sliver: at least 4 % of the slide (pictures are drawn at twice the CSS size).
    expect((big!.width * big!.height) / 4, where).toBeGreaterThan(0.04 * 1920 * 1080);
    const [w, h] = dom.largest[i]!;
    expect(Math.abs(big!.width / big!.height / (w / h) - 1), `${where}: aspect`).toBeLessThan(0.03);
  });
  expectClean(problems);
});

test("?print-pdf&notes puts each slide's notes beneath it, on a page grown to hold them", async ({
  page,
}) => {
  await page.goto('./?print-pdf&notes#/title');
  await expect(page.locator('.pdf-page .print-notes')).toHaveCount(ids.length, { timeout: 60_000 });
  const layout = await page.evaluate(() => {
    const p = document.querySelector<HTMLElement>('.pdf-page:nth-child(2)')!;
    const box = (e: Element): DOMRect => e.getBoundingClientRect();
    const rules = [...document.querySelectorAll('style')]
      .map((s) => s.textContent ?? '')
      .filter((t) => t.includes('@page'));
    return {
      page: box(p).toJSON() as DOMRect,
      slide: box(p.querySelector('section[data-slide]')!).toJSON() as DOMRect,
      notes: box(p.querySelector('.print-notes')!).toJSON() as DOMRect,
      text: p.querySelector('.print-notes')!.textContent ?? '',
      lastPageRule: rules.at(-1) ?? '',
    };
  });
  expect(layout.notes.top).toBeGreaterThanOrEqual(layout.slide.bottom);
  expect(layout.notes.bottom).toBeLessThanOrEqual(layout.page.bottom + 0.5);
  expect(layout.text).toMatch(/^Notes\S/);
  expect(layout.text.length).toBeGreaterThan(100);
  expect(layout.lastPageRule).toContain(`${Math.round(layout.page.height)}px`);
});
