#!/usr/bin/env node
// Where a frame's time goes, beyond what rAF intervals show: CPU time per drawn frame of every
// Chromium process and thread (from /proc, so Linux only) while a slide plays, with optional
// tweaks evaluated in the page first. Serves dist/ (run `npx vite build` first).
//   node scripts/frame-cost.mjs <slide id> ["js tweak" ...]
//   PERF_COMPOSITING=swiftshader  compositor on SwiftShader too (default: software, as without a GPU)
//   e.g. node scripts/frame-cost.mjs sine-ease "document.querySelector('.reveal .slides').style.visibility='hidden'"
import { chromium } from '@playwright/test';
import { readdirSync, readFileSync } from 'node:fs';
import { findChromium } from './ensure-chromium.mjs';
import { serve } from './serve.mjs';

const [id = 'title', ...tweaks] = process.argv.slice(2);
const server = await serve('dist', 4390 + Math.floor(Math.random() * 100));
const software = process.env.PERF_COMPOSITING !== 'swiftshader';
const browser = await chromium.launch({
  executablePath: findChromium(),
  args: [
    '--use-angle=swiftshader',
    '--enable-unsafe-swiftshader',
    ...(software ? ['--disable-gpu-compositing'] : []),
  ],
});

/** CPU milliseconds so far of every Chromium thread, by thread name (digits folded). */
const cpu = () => {
  const by = {};
  let total = 0;
  for (const p of readdirSync('/proc')) {
    if (!/^\d+$/.test(p)) continue;
    let comm;
    try {
      comm = readFileSync(`/proc/${p}/comm`, 'utf8').trim();
    } catch {
      continue;
    }
    if (!/^(chrom|headless)/.test(comm)) continue;
    for (const t of readdirSync(`/proc/${p}/task`)) {
      let st;
      try {
        st = readFileSync(`/proc/${p}/task/${t}/stat`, 'utf8');
      } catch {
        continue;
      }
      const name = st.slice(st.indexOf('(') + 1, st.lastIndexOf(')')).replace(/\d+/g, '#');
      const f = st.slice(st.lastIndexOf(')') + 2).split(' ');
      const ms = (Number(f[11]) + Number(f[12])) * 10; // utime + stime, 100 Hz ticks
      by[name] = (by[name] ?? 0) + ms;
      total += ms;
    }
  }
  return { total, by };
};

for (const tweak of ['', ...tweaks]) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  await page.goto(`${server.url}#/${id}`);
  await page.waitForTimeout(1200);
  if (tweak) await page.evaluate(tweak);
  await page.evaluate(() => window.__deck?.play());
  await page.waitForTimeout(400);
  const c0 = cpu();
  const frames = await page.evaluate(
    () =>
      new Promise((resolve) => {
        let n = 0;
        const start = performance.now();
        const f = (now) => {
          n++;
          if (now - start < 3000) requestAnimationFrame(f);
          else resolve(n);
        };
        requestAnimationFrame(f);
      }),
  );
  const c1 = cpu();
  const per = Object.entries(c1.by)
    .map(([k, v]) => [k, (v - (c0.by[k] ?? 0)) / frames])
    .filter(([, v]) => v >= 0.5)
    .sort((a, b) => b[1] - a[1])
    .map(([k, v]) => `${k} ${v.toFixed(1)}`)
    .join(', ');
  console.log(
    `${tweak || '(as is)'}\n  ${(frames / 3).toFixed(0)} frames/s, ${((c1.total - c0.total) / frames).toFixed(1)} ms CPU per frame: ${per}`,
  );
  await context.close();
}
await browser.close();
server.stop();
