import { expect, open, slideIds, test } from './fixtures';
import type { Page } from '@playwright/test';

/**
 * The deck in Traditional Chinese (?lang=zh-TW): <html lang>, every slide's visible words in
 * Chinese but for names, code and formulas, the language kept in every link the deck makes, and
 * the English deck fetching no other language.
 */

/** Latin words that may stay on a zh-TW screen: names, symbols, units, code and key names. */
const ALLOWED = new Set([
  // names of people, curves, tools, venues
  'Lagrange',
  'Hermite',
  'Bézier',
  'Bezier',
  'Catmull',
  'Rom',
  'Casteljau',
  'de',
  'Newton',
  'Raphson',
  'Parent',
  'Igarashi',
  'Moscovich',
  'Hughes',
  'Pixar',
  'Wen',
  'Chieh',
  'Lin',
  'SCA',
  // code, formats and libraries
  'three',
  'js',
  'CSS',
  'SVG',
  'JSON',
  'WebGL',
  'linear',
  'cubic',
  'bezier',
  'CatmullRomCurve3',
  'CubicBezierCurve3',
  'CurvePath',
  'easeInQuad',
  'easeOutQuad',
  'easeInOutQuad',
  'easeInOutSine',
  'easeInCubic',
  'easeOutCubic',
  'easeInOutCubic',
  'smoothstep',
  'speed',
  'curve',
  'json',
  // symbols and units of the formulas and readouts
  'sin',
  'cos',
  'arclength',
  'arcLength',
  'dx',
  'dy',
  'ds',
  'dt',
  'du',
  'dv',
  'dP',
  'px',
  'cm',
  'mm',
  'avar',
  'avars',
  'au',
  'bu',
  'ease',
  'Ctrl',
  'Esc',
  'Alt',
  'Shift',
  'Space',
  'PageDown',
  'PageUp',
  'Home',
  'End',
  'Delete',
]);

/** The visible Latin words of the page outside formulas, code, key names and text marked English. */
async function latinWords(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const skip = '.katex, .formula, code, pre, kbd, textarea, script, style, [lang^="en"], .clock-speed';
    const out: string[] = [];
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
      const el = n.parentElement;
      if (!el || el.closest(skip)) continue;
      if (!el.checkVisibility({ checkOpacity: true, checkVisibilityCSS: true })) continue;
      const r = el.getBoundingClientRect();
      if (r.width < 3 || r.height < 3) continue; // visually hidden (the live region, sr-only labels)
      for (const w of (n.textContent ?? '').match(/[A-Za-zÀ-ÿ]{2,}/g) ?? []) out.push(w);
    }
    return out;
  });
}

const ZH = '?lang=zh-TW';

test('zh-TW: <html lang>, the title, the toolbar and the language switch', async ({ page, problems }) => {
  await open(page, '#/keyframing', ZH);
  expect(await page.evaluate(() => document.documentElement.lang)).toBe('zh-Hant-TW');
  expect(await page.title()).toBe('關鍵影格內插');
  await expect(page.locator('section.present h2')).toHaveText('關鍵影格動畫');
  const sw = page.locator('section.present .lang-switch a');
  await expect(sw).toHaveText(['English', '繁體中文']);
  await expect(sw.nth(1)).toHaveAttribute('aria-current', 'true');
  // the switch keeps the slide and its state
  expect(await sw.nth(0).getAttribute('href')).toMatch(/\?lang=en#\/keyframing/);
  expect(problems.page).toEqual([]);
});

test('zh-TW: every slide reads in Chinese but for names, code and formulas', async ({ page, problems }) => {
  test.setTimeout(180_000);
  await open(page, '#/title', ZH);
  const english: string[] = [];
  for (const id of slideIds()) {
    await page.evaluate((h) => (location.hash = h), `#/${id}`);
    await page.waitForFunction(
      (i) => (window as unknown as { __deck: { slide(): string } }).__deck.slide() === i,
      id,
    );
    await page.waitForSelector(`section[data-slide="${id}"] .slide-body > *`, {
      state: 'attached',
      timeout: 20_000,
    });
    await page.waitForTimeout(200);
    const left = (await latinWords(page)).filter((w) => !ALLOWED.has(w));
    if (left.length) english.push(`${id}: ${[...new Set(left)].join(' ')}`);
  }
  expect(english, 'English words on a zh-TW slide').toEqual([]);
  expect(problems.page).toEqual([]);
});

test('zh-TW: the permalink, the embed code, the study view and the embed keep the language', async ({
  page,
  context,
}) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await open(page, '#/hermite', ZH);
  const copied = async (name: string): Promise<string> => {
    await page.locator('section.present .slide-toolbar button', { hasText: name }).click();
    return page.evaluate(() => navigator.clipboard.readText());
  };
  expect(await copied('複製連結')).toMatch(/\?lang=zh-TW#\/hermite/);
  const embed = await copied('複製嵌入碼');
  expect(embed).toMatch(/src="[^"]*\?lang=zh-TW&amp;embed#\/hermite"/);
  expect(embed).toContain('title="Hermite 曲線的建構"');
  // the study view's own link back and its switch
  await open(page, '#/hermite', `${ZH}&view=study`);
  await expect(page.locator('.study-switch')).toHaveAttribute('href', /lang=zh-TW/);
  await expect(page.locator('h1.study-title')).toHaveText('關鍵影格內插');
  await expect(page.locator('.study-header .lang-switch a[aria-current="true"]')).toHaveText('繁體中文');
  // an embed, as a course page would frame it
  await open(page, '#/hermite', `?embed&lang=zh-TW`);
  await expect(page.locator('.open-full')).toHaveAttribute('href', /lang=zh-TW/);
  await expect(page.locator('.open-full')).toHaveText('在完整講義中開啟');
});

test('the browser’s language chooses zh-TW and writes it into the address; English stays as it was', async ({
  browser,
}) => {
  const zh = await browser.newContext({ locale: 'zh-TW', serviceWorkers: 'block' });
  const page = await zh.newPage();
  await open(page, '#/bezier');
  expect(page.url()).toContain('lang=zh-TW');
  expect(await page.evaluate(() => document.documentElement.lang)).toBe('zh-Hant-TW');
  await zh.close();
  const en = await browser.newContext({ locale: 'en-US', serviceWorkers: 'block' });
  const p2 = await en.newPage();
  await open(p2, '#/bezier');
  expect(p2.url()).not.toContain('lang=');
  expect(await p2.evaluate(() => document.documentElement.lang)).toBe('en');
  await en.close();
});

test('English fetches no other language; zh-TW fetches its catalogue and the words of the demos it opens', async ({
  page,
}) => {
  const zhFiles = (): Promise<string[]> =>
    page.evaluate(() =>
      performance
        .getEntriesByType('resource')
        .map((e) => e.name)
        .filter((n) => /zh-TW/.test(n)),
    );
  await open(page, '#/keyframing');
  await page.keyboard.press('ArrowRight');
  await page.waitForTimeout(500);
  expect(await zhFiles()).toEqual([]);
  await open(page, '#/keyframing', ZH);
  const files = await zhFiles();
  expect(files.some((f) => /\/zh-TW-[^/]*\.js$/.test(f))).toBe(true);
  expect(files.some((f) => /demo-text\.zh-TW-[^/]*\.js$/.test(f))).toBe(true);
});
