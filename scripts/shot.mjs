// Look at what we built: node scripts/shot.mjs '#/title' out.png [width height] [?query]
// Serves dist/, or OUT_DIR when set (build there with: npx vite build --outDir $OUT_DIR --emptyOutDir).
import { chromium } from '@playwright/test';
import { spawn } from 'node:child_process';
import { findChromium } from './ensure-chromium.mjs';

const [hash = '#/title', out = '/tmp/shot.png', w = '1280', h = '720', query = ''] = process.argv.slice(2);
const port = 4190 + Math.floor(Math.random() * 100);
const server = spawn('node_modules/.bin/vite', ['preview', '--bypass-lock', '--port', String(port), '--strictPort', '--host', '127.0.0.1', ...(process.env.OUT_DIR ? ['--outDir', process.env.OUT_DIR] : [])], { stdio: 'ignore', detached: true });
for (let i = 0; i < 100; i++) {
  try {
    await fetch(`http://127.0.0.1:${port}/`);
    break;
  } catch {
    await new Promise((r) => setTimeout(r, 100));
  }
}
const browser = await chromium.launch({
  executablePath: findChromium(),
  args: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--disable-background-networking', '--disable-component-update', '--no-first-run'],
});
const page = await browser.newPage({ viewport: { width: Number(w), height: Number(h) } });
page.on('console', (m) => console.log('console:', m.type(), m.text()));
page.on('pageerror', (e) => console.log('pageerror:', e.message));
await page.goto(`http://127.0.0.1:${port}/${query}${hash}`);
await page.waitForTimeout(Number(process.env.WAIT ?? 1500));
if (process.env.DARK) {
  await page.keyboard.press('d');
  await page.waitForTimeout(800);
}
await page.screenshot({ path: out });
await browser.close();
process.kill(-server.pid);
console.log('wrote', out);
