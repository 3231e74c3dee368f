import { createServer, type Server } from 'node:http';
import { readFileSync, existsSync, statSync } from 'node:fs';
import { extname, join, normalize } from 'node:path';
import type { AddressInfo } from 'node:net';
import { gzipSync } from 'node:zlib';
import { expect, expectClean, test } from './fixtures';

const CSP =
  "default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; font-src 'self' data:";
const TYPES: Record<string, string> = {
  '.html': 'text/html',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.svg': 'image/svg+xml',
  '.webmanifest': 'application/manifest+json',
};

// The built site in a sub-folder of a plain static server that sends the strict CSP as a header,
// as a course author would host it.
let server: Server;
let base = '';
test.beforeAll(async () => {
  server = createServer((req, res) => {
    const url = new URL(req.url ?? '/', 'http://x');
    if (!url.pathname.startsWith('/courses/animation/keyframing/')) return void res.writeHead(404).end();
    let rel = normalize(decodeURIComponent(url.pathname.slice('/courses/animation/keyframing/'.length)));
    if (rel === '.' || rel === '') rel = 'index.html';
    const file = join('dist', rel);
    if (rel.startsWith('..') || !existsSync(file) || statSync(file).isDirectory())
      return void res.writeHead(404).end();
    res.writeHead(200, {
      'Content-Type': TYPES[extname(file)] ?? 'application/octet-stream',
      'Content-Security-Policy': CSP,
    });
    res.end(readFileSync(file));
  });
  await new Promise<void>((r) => server.listen(0, '127.0.0.1', r));
  base = `http://127.0.0.1:${(server.address() as AddressInfo).port}/courses/animation/keyframing/`;
});
test.afterAll(() => server.close());

test('served from a sub-folder under the strict CSP: opens at #/title, → turns, ?embed shows one slide', async ({
  page,
  problems,
}) => {
  await page.goto(`${base}#/title`);
  await page.waitForSelector('html[data-ready="1"]');
  await page.keyboard.press('ArrowRight');
  await expect(page).toHaveURL(/#\/keyframing$/);
  await page.goto(`${base}?embed#/title`);
  await page.waitForSelector('html[data-ready="1"]');
  await expect(page.locator('section[data-slide]')).toHaveCount(1);
  // KaTeX and its fonts load on first use, from the same folder, under the same policy.
  await page.goto(`${base}#/hermite-matrix`);
  await page.waitForSelector('html[data-ready="1"]');
  await expect(page.locator('.katex').first()).toBeVisible();
  expectClean(problems);
});

test.describe('offline from a sub-folder', () => {
  test.use({ serviceWorkers: 'allow' });
  test("the service worker's scope and the manifest's start and scope are the sub-folder; the page reloads offline", async ({
    context,
    page,
    problems,
  }) => {
    test.setTimeout(90_000);
    await page.goto(`${base}#/hermite`);
    await page.waitForSelector('html[data-ready="1"]');
    const scope = await page.evaluate(() => navigator.serviceWorker.ready.then((r) => r.scope));
    expect(scope).toBe(base);
    await page.waitForFunction(() => !!navigator.serviceWorker.controller, null, { timeout: 60_000 });
    const manifest = await page.evaluate(async () => {
      const href = new URL(document.querySelector<HTMLLinkElement>('link[rel="manifest"]')!.href);
      const m = (await (await fetch(href)).json()) as {
        start_url: string;
        scope: string;
        icons: { src: string }[];
      };
      return {
        start: new URL(m.start_url, href).href,
        scope: new URL(m.scope, href).href,
        icon: new URL(m.icons[0]!.src, href).href,
      };
    });
    expect(manifest).toEqual({ start: base, scope: base, icon: `${base}favicon.svg` });
    await context.setOffline(true);
    await page.reload();
    await page.waitForSelector('html[data-ready="1"]', { timeout: 30_000 });
    await expect(page.locator('section[data-slide="hermite"] .mount-error')).toHaveCount(0);
    await expect(page.locator('section[data-slide="hermite"] .panel-view').first()).toBeVisible();
    await context.setOffline(false);
    expectClean(problems);
  });
});

test('initial JS + CSS stays under 300 KiB gzip (deterministic: bytes of the build)', () => {
  const html = readFileSync('dist/index.html', 'utf8');
  const files = [...html.matchAll(/(?:src|href)="\.\/(assets\/[^"]+\.(?:js|css))"/g)].map((m) => m[1]!);
  expect(files.length).toBeGreaterThan(0);
  const bytes = files.reduce((n, f) => n + gzipSync(readFileSync(join('dist', f)), { level: 9 }).length, 0);
  expect(bytes).toBeLessThan(300 * 1024);
});

test('the build ships the licence notices of three.js, reveal.js and KaTeX, served beside the deck', async ({
  request,
}) => {
  const text = readFileSync('dist/THIRD-PARTY-NOTICES.md', 'utf8');
  for (const pkg of ['three', 'reveal.js', 'katex']) {
    const { version } = JSON.parse(readFileSync(`node_modules/${pkg}/package.json`, 'utf8')) as {
      version: string;
    };
    const head = `## ${pkg} - ${version} (MIT)`;
    const start = text.indexOf(head);
    expect(start, head).toBeGreaterThanOrEqual(0);
    const next = text.indexOf('\n## ', start + head.length);
    const section = text.slice(start, next < 0 ? undefined : next);
    // The package's own copyright line and the MIT permission notice, as its LICENSE file has them.
    const copyright = readFileSync(`node_modules/${pkg}/LICENSE`, 'utf8')
      .split('\n')
      .find((l) => /Copyright/.test(l))!;
    expect(section).toContain(copyright.trim());
    expect(section).toContain('Permission is hereby granted, free of charge');
  }
  const served = await request.get(`${base}THIRD-PARTY-NOTICES.md`);
  expect(served.status()).toBe(200);
  expect(await served.text()).toBe(text);
});
