// The phone figures of `npm run perf`: at 390x844, devicePixelRatio 3, touch, the study view
// (?view=study) scrolled from top to bottom, and one reflowed embed (?embed#/hermite) played and
// dragged, each against the blank three.js page at the same size and ratio, measured alone after it.

import { dragRound } from './perf-drag.mjs';

const PHONE = { viewport: { width: 390, height: 844 }, deviceScaleFactor: 3, hasTouch: true, isMobile: true };
/** Scroll speed of the study run: about 1.8 px a frame at DPR 3 per CSS px, a brisk read (≈ 1700 CSS px/s). */
const SCROLL_PX_PER_FRAME = Number(process.env.PERF_SCROLL_PX ?? 28);
const SCROLL_MAX_MS = Number(process.env.PERF_SCROLL_MS ?? 40000);

/** rAF intervals while the page scrolls itself down by `px` a frame, to the end or for at most `maxMs`. */
const scrollThrough = (page, px, maxMs) =>
  page.evaluate(
    ([px, maxMs]) =>
      new Promise((resolve) => {
        const out = [];
        let last = 0;
        const start = performance.now();
        const f = (now) => {
          if (last) out.push(now - last);
          last = now;
          const end = window.scrollY + window.innerHeight >= document.documentElement.scrollHeight - 1;
          if (end || now - start > maxMs)
            resolve({ out, y: window.scrollY, end, mounts: window.__study.log().mounts });
          else {
            window.scrollBy(0, px);
            requestAnimationFrame(f);
          }
        };
        requestAnimationFrame(f);
      }),
    [px, maxMs],
  );

/**
 * Runs both phone measurements in `browser`; `intervals(page, ms)` and `pct(xs, p)` are perf.mjs's.
 * Returns Markdown lines for BENCHMARKS.md.
 */
export async function measurePhone(browser, { deckUrl, blankUrl, intervals, pct, dragMs }) {
  const ctx = await browser.newContext(PHONE);
  const page = await ctx.newPage();
  const blank = await ctx.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  const base = async () => {
    await blank.bringToFront();
    await blank.goto(blankUrl);
    await blank.waitForTimeout(300);
    const b = await intervals(blank, 1500);
    await blank.goto('about:blank');
    return b;
  };
  const rows = [];

  // The study view, top to bottom: demos mount as they come near and are given back behind.
  await page.bringToFront();
  await page.goto(`${deckUrl}?view=study`);
  await page.waitForSelector('html[data-ready="1"]');
  await page.waitForTimeout(500);
  const s = await scrollThrough(page, SCROLL_PX_PER_FRAME, SCROLL_MAX_MS);
  const sb = await base();
  rows.push({
    what: `study view scrolled ${s.end ? 'top to bottom' : `to y = ${Math.round(s.y)}`} (${Math.round(s.y)} px, ${s.mounts} demo mounts)`,
    all: s.out,
    base: sb,
  });

  // A reflowed embed: the frame a phone-width course page gives it; its clock plays, a handle is dragged.
  await page.bringToFront();
  await page.goto(`${deckUrl}?embed#/hermite`);
  await page.waitForSelector('html[data-ready="1"]');
  await page.waitForTimeout(300);
  await page.evaluate(() => window.__deck.play());
  const play = await intervals(page, 3000);
  await page.evaluate(() => window.__deck.pause());
  const drag = await dragRound(page, page.locator('section[data-slide="hermite"] .handle:visible'), {
    ms: dragMs,
    rx: 30,
    ry: 20,
    intervals,
    scroll: true,
  });
  const reflowed = await page.evaluate(() => document.documentElement.classList.contains('layout-reflow'));
  const eb = await base();
  rows.push({
    what: `embed \`?embed#/hermite\`${reflowed ? ', reflowed' : ' (not reflowed)'}: 3 s playing + ${dragMs / 1000} s drag`,
    all: [...play, ...drag],
    base: eb,
  });
  await ctx.close();

  const f = (x, d = 1) => x.toFixed(d);
  const lines = [
    '',
    `Phone: 390x844, devicePixelRatio 3 (the renderer caps it at 2, as the blank page does), touch; study view scrolled by script ${SCROLL_PX_PER_FRAME} CSS px a frame.`,
    '',
    '| run | frames | p50 ms | p95 ms | p99 ms | blank p95 ms | p95 / blank | long frames (> 50 ms) | budget |',
    '|---|---|---|---|---|---|---|---|---|',
  ];
  for (const r of rows) {
    const ratio = pct(r.all, 95) / pct(r.base, 95);
    lines.push(
      `| ${r.what} | ${r.all.length} | ${f(pct(r.all, 50))} | ${f(pct(r.all, 95))} | ${f(pct(r.all, 99))} | ${f(pct(r.base, 95))} | ${f(ratio, 2)} | ${r.all.filter((x) => x > 50).length} | ${ratio <= 1.1 ? 'ok' : '**over**'} |`,
    );
  }
  if (errors.length) lines.push(`- Phone page errors: ${errors.length}: ${errors.slice(0, 3).join(' | ')}`);
  return lines;
}
