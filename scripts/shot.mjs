// Look at what we built: node scripts/shot.mjs '#/title' out.png [width height] [?query]
// Serves dist/, or OUT_DIR when set (build there with: npx vite build --outDir $OUT_DIR --emptyOutDir).
import { chromium } from '@playwright/test';
import { findChromium } from './ensure-chromium.mjs';
import { serve } from './serve.mjs';

const [hash = '#/title', out = '/tmp/shot.png', w = '1280', h = '720', query = ''] = process.argv.slice(2);
const server = await serve(process.env.OUT_DIR ?? 'dist', 4190 + Math.floor(Math.random() * 100));
const browser = await chromium.launch({
  executablePath: findChromium(),
  args: [
    '--use-angle=swiftshader',
    '--enable-unsafe-swiftshader',
    '--disable-background-networking',
    '--disable-component-update',
    '--no-first-run',
  ],
});
const page = await browser.newPage({ viewport: { width: Number(w), height: Number(h) } });
page.on('console', (m) => console.log('console:', m.type(), m.text()));
page.on('pageerror', (e) => console.log('pageerror:', e.message));
await page.goto(`${server.url}${query}${hash}`);
await page.waitForTimeout(Number(process.env.WAIT ?? 1500));
if (process.env.DARK) {
  await page.keyboard.press('d');
  await page.waitForTimeout(800);
}
await page.screenshot({ path: out });
await browser.close();
server.stop();
console.log('wrote', out);
