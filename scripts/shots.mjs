// Screenshots of every slide (or those named): node scripts/shots.mjs /tmp/shots [id,id] — serves dist/, or OUT_DIR when set.
import { chromium } from '@playwright/test';
import { mkdirSync } from 'node:fs';
import { findChromium } from './ensure-chromium.mjs';
import { serve } from './serve.mjs';

const [dir = '/tmp/shots', only = ''] = process.argv.slice(2);
mkdirSync(dir, { recursive: true });
const server = await serve(process.env.OUT_DIR ?? 'dist', 4490 + Math.floor(Math.random() * 100));
const browser = await chromium.launch({
  executablePath: findChromium(),
  args: [
    '--use-angle=swiftshader',
    '--enable-unsafe-swiftshader',
    '--disable-background-networking',
    '--no-first-run',
  ],
});
const page = await browser.newPage({
  viewport: { width: Number(process.env.W ?? 1280), height: Number(process.env.H ?? 720) },
});
page.on('pageerror', (e) => console.log('pageerror:', e.message));
page.on('console', (m) => m.type() === 'error' && console.log('console:', m.text()));
await page.goto(`${server.url}#/title`);
await page.waitForSelector('html[data-ready="1"]');
if (process.env.DARK) await page.keyboard.press('d');
const ids = only ? only.split(',') : await page.evaluate(() => window.__deck.ids());
for (const id of ids) {
  await page.evaluate((id) => window.__deck.goTo(id), id);
  await page.waitForTimeout(900);
  await page.screenshot({ path: `${dir}/${id}.png` });
}
await browser.close();
server.stop();
console.log(`${ids.length} shots in ${dir}`);
