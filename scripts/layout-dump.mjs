// The layout of every slide as text (each element's tag, classes, box and own text), to compare two
// builds exactly where screenshots differ by their canvases' timing:
// OUT_DIR=dist node scripts/layout-dump.mjs out.txt [width height]
import { chromium } from '@playwright/test';
import { writeFileSync } from 'node:fs';
import { findChromium } from './ensure-chromium.mjs';
import { serve } from './serve.mjs';

const [out = '/tmp/layout.txt', w = '1920', h = '1080'] = process.argv.slice(2);
const server = await serve(process.env.OUT_DIR ?? 'dist', 4590 + Math.floor(Math.random() * 100));
const browser = await chromium.launch({
  executablePath: findChromium(),
  args: [
    '--use-angle=swiftshader',
    '--enable-unsafe-swiftshader',
    '--disable-background-networking',
    '--no-first-run',
  ],
});
const page = await browser.newPage({ viewport: { width: Number(w), height: Number(h) } });
await page.goto(`${server.url}${process.env.QUERY ?? ''}#/title`);
await page.waitForSelector('html[data-ready="1"]');
const ids = await page.evaluate(() => window.__deck.ids());
const lines = [];
for (const id of ids) {
  await page.evaluate((id) => window.__deck.goTo(id), id);
  await page.waitForTimeout(700);
  const dump = await page.evaluate(() => {
    const root = document.querySelector('.reveal .slides section.present') ?? document.body;
    const r = (v) => Math.round(v * 10) / 10;
    return [...root.querySelectorAll('*')]
      .filter((e) => !e.closest('.katex-mathml'))
      .map((e) => {
        const b = e.getBoundingClientRect();
        const own = [...e.childNodes]
          .filter((n) => n.nodeType === 3)
          .map((n) => n.textContent.trim())
          .join(' ')
          .slice(0, 60);
        return `${e.tagName.toLowerCase()}.${[...e.classList].sort().join('.')} ${r(b.x)},${r(b.y)} ${r(b.width)}x${r(b.height)} ${own}`;
      });
  });
  lines.push(`# ${id}`, ...dump);
}
writeFileSync(out, lines.join('\n') + '\n');
await browser.close();
server.stop();
console.log(`${ids.length} slides, ${lines.length} lines in ${out}`);
