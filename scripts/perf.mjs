#!/usr/bin/env node
// npm run perf: frame intervals, script work, bundle size, first frame and memory of every slide,
// in headless Chromium with software WebGL at 1280x720, devicePixelRatio 1, against a blank
// three.js page measured in the same run. Budgets: docs/budgets.md. Prints a Markdown table.
import { chromium } from '@playwright/test';
import { execSync } from 'node:child_process';
import { readFileSync, writeFileSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { findChromium } from './ensure-chromium.mjs';
import { dragRound } from './perf-drag.mjs';
import { measurePhone } from './perf-phone.mjs';
import { serve } from './serve.mjs';

const W = 1280;
const H = 720;
const PLAY_MS = Number(process.env.PERF_PLAY_MS ?? 3000);
const DRAG_MS = Number(process.env.PERF_DRAG_MS ?? 2000);
const CHANGES = process.env.PERF_PHONE === 'only' ? 0 : Number(process.env.PERF_CHANGES ?? 500);
const PHONE_ONLY = process.env.PERF_PHONE === 'only';
const only = PHONE_ONLY ? [] : process.env.PERF_SLIDES?.split(',');
// PERF_PORT: where the site is served (the blank page on the next port), for runs side by side.
const PORT = Number(process.env.PERF_PORT ?? 4280);
// How Chromium runs on a laptop without a GPU: SwiftShader renders WebGL only, the compositor works
// in software ("WebGL fallback" in Chromium's docs/gpu/swiftshader.md). PERF_COMPOSITING=swiftshader
// instead runs the compositor on SwiftShader too, as GPU-less test bots do to exercise GPU code
// paths: every layer is then redrawn through emulated GL on every frame, a heavier and less
// realistic load, reported beside the first in BENCHMARKS.md.
const COMPOSITING = process.env.PERF_COMPOSITING === 'swiftshader' ? 'swiftshader' : 'software';

execSync('npx vite build perf --outDir ../dist-perf --emptyOutDir --base ./ --logLevel error', {
  stdio: 'inherit',
});

const servers = [await serve('dist', PORT), await serve('dist-perf', PORT + 1)];

const browser = await chromium.launch({
  executablePath: findChromium(),
  args: [
    '--use-angle=swiftshader',
    '--enable-unsafe-swiftshader',
    ...(COMPOSITING === 'software' ? ['--disable-gpu-compositing'] : []),
    '--disable-background-networking',
    '--disable-component-update',
    '--no-first-run',
    '--enable-precise-memory-info',
    '--disable-renderer-backgrounding',
    '--disable-background-timer-throttling',
  ],
});
const context = await browser.newContext({ viewport: { width: W, height: H }, deviceScaleFactor: 1 });
const deck = await context.newPage();
const blank = await context.newPage();
const errors = [];
deck.on('pageerror', (e) => errors.push(e.message));
deck.on('console', (m) => m.type() === 'error' && errors.push(m.text()));

const t0 = Date.now();
await deck.goto(`http://127.0.0.1:${PORT}/#/title`);
await deck.waitForSelector('html[data-ready="1"]');
await deck.waitForFunction(() => window.__deck.firstDrawAt() > 0);
const firstFrameMs = await deck.evaluate(() => window.__deck.firstDrawAt());

/** rAF intervals for `ms` milliseconds, measured in the page. */
const intervals = (page, ms) =>
  page.evaluate(
    (ms) =>
      new Promise((resolve) => {
        const out = [];
        let last = 0;
        const start = performance.now();
        const f = (now) => {
          if (last) out.push(now - last);
          last = now;
          if (now - start < ms) requestAnimationFrame(f);
          else resolve(out);
        };
        requestAnimationFrame(f);
      }),
    ms,
  );
const pct = (xs, p) => {
  if (!xs.length) return 0;
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor((p / 100) * s.length))];
};

// Script time per frame, two ways. Wall: measured in the page around the stage's frame and its
// pointer handlers (scene/render/stats.ts). CPU: from a Chromium trace of the same window, the thread
// time of every script task on the page's main thread (animation frames, input events, timers,
// messages), summed per frame. The budget is on the CPU figure: with two cores shared by the GPU
// process's SwiftShader threads and the compositor, the main thread is often descheduled inside
// a frame (traced: 7.2 ms of wall time with 0.9 ms on the CPU), which is the machine's contention,
// not script work; it shows in the frame-interval budget instead. Both are printed.
const TRACE = process.env.PERF_TRACE !== '0';
const TRACE_CATEGORIES = ['devtools.timeline', 'disabled-by-default-devtools.timeline.frame'];
// The script tasks of the traced categories (v8.* events are in a category not traced).
const SCRIPT_TASKS = new Set([
  'FireAnimationFrame',
  'EventDispatch',
  'TimerFire',
  'FunctionCall',
  'FireIdleCallback',
  'EvaluateScript',
]);
function scriptCpuPerFrame(events) {
  // The page's main thread: the renderer main thread that fired the most animation frames.
  const count = new Map();
  for (const e of events)
    if (e.name === 'FireAnimationFrame')
      count.set(`${e.pid}:${e.tid}`, (count.get(`${e.pid}:${e.tid}`) ?? 0) + 1);
  const main = [...count].sort((a, b) => b[1] - a[1])[0]?.[0];
  if (!main) return [];
  const mine = events.filter((e) => `${e.pid}:${e.tid}` === main);
  const frames = mine
    .filter((e) => e.name === 'BeginMainThreadFrame')
    .map((e) => e.ts)
    .sort((a, b) => a - b);
  const frameOf = (ts) => {
    let lo = 0;
    let hi = frames.length - 1;
    if (!(ts >= frames[0]) || ts >= frames[hi]) return -1;
    while (hi - lo > 1) {
      const mid = (lo + hi) >> 1;
      if (frames[mid] <= ts) lo = mid;
      else hi = mid;
    }
    return lo;
  };
  const per = new Array(Math.max(0, frames.length - 1)).fill(0);
  const deckRan = new Array(per.length).fill(false);
  // Top-level script tasks only: a FunctionCall inside an EventDispatch is counted once.
  const tasks = mine
    .filter((e) => e.ph === 'X' && SCRIPT_TASKS.has(e.name) && typeof e.tdur === 'number')
    .sort((a, b) => a.ts - b.ts || b.dur - a.dur);
  let end = -Infinity;
  for (const t of tasks) {
    const k = frameOf(t.ts);
    if (k >= 0 && t.name === 'FunctionCall' && String(t.args?.data?.url ?? '').includes('/assets/'))
      deckRan[k] = true;
    if (t.ts < end) continue; // nested in the task before
    end = t.ts + t.dur;
    if (k >= 0) per[k] += t.tdur / 1000;
  }
  // Frames in which the deck's own code ran, as the in-page figure counts frames the stage drew.
  return per.filter((_, k) => deckRan[k]);
}

const ids = await deck.evaluate(() => window.__deck.ids());
const rows = [];
for (const id of ids.filter((i) => !only || only.includes(i))) {
  await deck.bringToFront();
  await deck.evaluate((id) => window.__deck.goTo(id), id);
  await deck.waitForTimeout(300);
  await deck.evaluate((hide) => {
    // PERF_PROBE=hide-dom: the slide DOM hidden, to see what the canvas alone costs.
    if (hide === 'hide-dom') document.querySelector('.reveal').style.visibility = 'hidden';
    if (hide === 'hide-clock')
      document.querySelectorAll('.clock-bar').forEach((e) => (e.style.visibility = 'hidden'));
    window.__deck.frameWork();
    window.__deck.play();
  }, process.env.PERF_PROBE ?? '');
  if (TRACE) await browser.startTracing(deck, { categories: TRACE_CATEGORIES });
  const play = await intervals(deck, PLAY_MS);
  await deck.evaluate(() => window.__deck.pause());
  const drag = await dragRound(deck, deck.locator(`section[data-slide="${id}"] .handle:visible`), {
    ms: DRAG_MS,
    rx: 40,
    ry: 30,
    intervals,
  });
  const cpu = TRACE
    ? scriptCpuPerFrame(JSON.parse((await browser.stopTracing()).toString()).traceEvents)
    : [];
  const work = await deck.evaluate(() => window.__deck.frameWork());
  // The blank page runs only while it is measured: left running, it would compete with the deck.
  await blank.bringToFront();
  await blank.goto(`http://127.0.0.1:${PORT + 1}/`);
  await blank.waitForTimeout(300);
  const base = await intervals(blank, 1500);
  await blank.goto('about:blank');
  const all = [...play, ...drag];
  rows.push({
    id,
    p50: pct(all, 50),
    p95: pct(all, 95),
    p99: pct(all, 99),
    blankP95: pct(base, 95),
    ratio: pct(all, 95) / pct(base, 95),
    workP95: pct(work, 95),
    cpuP95: pct(cpu, 95),
    longDuringDrag: drag.filter((x) => x > 50).length,
    long: all.filter((x) => x > 50).length,
  });
  process.stderr.write(`${id} `);
}
process.stderr.write('\n');

// Memory: 500 slide changes, then GC, against the baseline after one round.
await deck.bringToFront();
const cdp = await context.newCDPSession(deck);
const heap = async () => {
  await cdp.send('HeapProfiler.collectGarbage');
  await deck.waitForTimeout(200);
  await cdp.send('HeapProfiler.collectGarbage');
  return deck.evaluate(() => performance.memory.usedJSHeapSize);
};
for (const id of ids) await deck.evaluate((id) => window.__deck.goTo(id), id);
await deck.evaluate(() => window.__deck.goTo('title'));
await deck.waitForTimeout(400);
const heap0 = await heap();
const mem0 = await deck.evaluate(() => window.__deck.memory());
for (let i = 0; i < CHANGES; i++)
  await deck.evaluate((id) => window.__deck.goTo(id), ids[(i + 1) % ids.length]);
await deck.evaluate(() => window.__deck.goTo('title'));
await deck.waitForTimeout(400);
const heap1 = await heap();
const mem1 = await deck.evaluate(() => window.__deck.memory());
const contexts = await deck.evaluate(() => document.querySelectorAll('canvas').length);

// Initial JS + CSS of a page, gzip: the files its index.html loads.
const initialBytes = (dir) => {
  const html = readFileSync(`${dir}/index.html`, 'utf8');
  const files = [...html.matchAll(/(?:src|href)="\.\/(assets\/[^"]+\.(?:js|css))"/g)].map((m) => m[1]);
  return files.reduce((n, f) => n + gzipSync(readFileSync(`${dir}/${f}`), { level: 9 }).length, 0);
};
const deckBytes = initialBytes('dist');
const blankBytes = initialBytes('dist-perf');

// The study view and a reflowed embed on a phone (PERF_PHONE=0 skips them; PERF_PHONE=only runs nothing else).
const phoneLines =
  process.env.PERF_PHONE === '0'
    ? []
    : await measurePhone(browser, {
        deckUrl: `http://127.0.0.1:${PORT}/`,
        blankUrl: `http://127.0.0.1:${PORT + 1}/`,
        intervals,
        pct,
        dragMs: DRAG_MS,
      });

await browser.close();
for (const s of servers) s.stop();

const f = (x, d = 1) => x.toFixed(d);
const ok = (b) => (b ? 'ok' : '**over**');
const lines = [];
lines.push(
  `Run: ${new Date().toISOString().slice(0, 10)}, ${W}x${H}, devicePixelRatio 1, headless Chromium, WebGL on SwiftShader, ${COMPOSITING === 'software' ? 'software compositing (as without a GPU)' : 'compositing on SwiftShader too'}, ${PLAY_MS / 1000} s playing + ${DRAG_MS / 1000} s drag per slide, ${Math.round((Date.now() - t0) / 1000)} s in all.`,
);
lines.push('');
lines.push(
  '| slide | p50 ms | p95 ms | p99 ms | blank p95 ms | p95 / blank | script p95 ms, CPU | script p95 ms, wall | long frames (drag) | budget |',
);
lines.push('|---|---|---|---|---|---|---|---|---|---|');
for (const r of rows) {
  const script = TRACE ? r.cpuP95 : r.workP95;
  const pass = r.ratio <= 1.1 && script < 4 && r.longDuringDrag === 0;
  lines.push(
    `| ${r.id} | ${f(r.p50)} | ${f(r.p95)} | ${f(r.p99)} | ${f(r.blankP95)} | ${f(r.ratio, 2)} | ${TRACE ? f(r.cpuP95, 2) : '-'} | ${f(r.workP95, 2)} | ${r.long} (${r.longDuringDrag}) | ${ok(pass)} |`,
  );
}
lines.push('');
lines.push(
  `- Initial JS + CSS, gzip (index.html's files; the deck then fetches the reveal.js chunk at once, counted in \`node scripts/budget.mjs\`'s first view): deck ${(deckBytes / 1024).toFixed(1)} KiB (budget 300 KiB: ${ok(deckBytes < 300 * 1024)}); bare three.js scene built the same way ${(blankBytes / 1024).toFixed(1)} KiB.`,
);
lines.push(`- First drawn frame of \`title\`: ${f(firstFrameMs, 0)} ms after navigation start.`);
lines.push(
  `- After ${CHANGES} slide changes: JS heap ${f((heap1 - heap0) / 1048576, 2)} MiB from baseline (budget 2 MiB: ${ok(heap1 - heap0 < 2 * 1048576)}); renderer geometries ${mem1.geometries} vs ${mem0.geometries}, textures ${mem1.textures} vs ${mem0.textures} (${ok(mem1.geometries <= mem0.geometries && mem1.textures <= mem0.textures)}); canvases in the window: ${contexts}.`,
);
lines.push(...phoneLines);
if (errors.length) lines.push(`- Page errors: ${errors.length}: ${errors.slice(0, 3).join(' | ')}`);
const out = lines.join('\n');
console.log(out);
writeFileSync('perf-results.md', out + '\n');
