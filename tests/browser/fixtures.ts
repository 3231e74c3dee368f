import { test as base, expect, type Page, type Locator } from '@playwright/test';
import { readFileSync, existsSync } from 'node:fs';

/** Slide ids in lecture order that exist as files (the registry picks files up by name). */
export function slideIds(): string[] {
  const src = readFileSync('src/slides/index.ts', 'utf8');
  const order = src.slice(src.indexOf('ORDER = ['), src.indexOf('] as const'));
  return [...order.matchAll(/'([a-z0-9-]+)'/g)]
    .map((m) => m[1]!)
    .filter((id) => existsSync(`src/slides/${id}/slide.ts`));
}

export interface Problems {
  console: string[];
  page: string[];
  csp: string[];
}

/**
 * Every test page reports console errors, page errors and CSP violations, and counts the WebGL
 * contexts it creates (a renderer per slide would run out at ~16).
 */
export const test = base.extend<{ problems: Problems }>({
  problems: async ({ page }, use) => {
    const problems: Problems = { console: [], page: [], csp: [] };
    page.on('console', (m) => {
      if (m.type() === 'error') problems.console.push(m.text());
    });
    page.on('pageerror', (e) => problems.page.push(e.message));
    await page.addInitScript(() => {
      const w = window as unknown as { __glContexts: number; __csp: string[] };
      w.__glContexts = 0;
      w.__csp = [];
      document.addEventListener('securitypolicyviolation', (e) =>
        w.__csp.push(`${e.violatedDirective} ${e.blockedURI}`),
      );
      const seen = new WeakSet<object>();
      const orig = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (
        this: HTMLCanvasElement,
        type: string,
        ...rest: unknown[]
      ) {
        const ctx = (orig as (...a: unknown[]) => unknown).call(this, type, ...rest);
        if (ctx && /webgl/.test(type) && !seen.has(ctx as object)) {
          seen.add(ctx as object);
          w.__glContexts++;
        }
        return ctx;
      } as typeof orig;
    });
    await use(problems);
    const csp = await page
      .evaluate(() => (window as unknown as { __csp?: string[] }).__csp ?? [])
      .catch(() => []);
    problems.csp.push(...csp);
  },
});

export { expect };

/** Open the deck at a hash (and query) and wait until the slide is mounted. */
export async function open(page: Page, hash = '#/title', query = ''): Promise<void> {
  await page.goto(`./${query}${hash}`);
  await page.waitForSelector('html[data-ready="1"]', { timeout: 30_000 });
  await page.evaluate(() => document.fonts.ready);
  await page.waitForTimeout(150);
}

export async function currentSlide(page: Page): Promise<string | null> {
  return page.evaluate(() => (window as unknown as { __deck: { slide(): string | null } }).__deck.slide());
}

export async function params(page: Page): Promise<unknown> {
  return page.evaluate(() => (window as unknown as { __deck: { params(): unknown } }).__deck.params());
}

export async function glContexts(page: Page): Promise<number> {
  return page.evaluate(() => (window as unknown as { __glContexts: number }).__glContexts);
}

export async function memory(page: Page): Promise<{ geometries: number; textures: number }> {
  return page.evaluate(() =>
    (window as unknown as { __deck: { memory(): { geometries: number; textures: number } } }).__deck.memory(),
  );
}

/** The current slide's section. */
export function section(page: Page, id: string): Locator {
  return page.locator(`section[data-slide="${id}"]`);
}

/**
 * True when the WebGL canvas draws something inside the element: the element's pixels change
 * when the shared canvas behind it is hidden.
 */
export async function drawsInside(page: Page, el: Locator): Promise<boolean> {
  await page.waitForTimeout(100);
  const withCanvas = await el.screenshot({ animations: 'disabled' });
  await page.evaluate(() =>
    document.querySelector<HTMLElement>('.gl-canvas')!.style.setProperty('visibility', 'hidden'),
  );
  const without = await el.screenshot({ animations: 'disabled' });
  await page.evaluate(() =>
    document.querySelector<HTMLElement>('.gl-canvas')!.style.removeProperty('visibility'),
  );
  return !withCanvas.equals(without);
}

export function expectClean(problems: Problems): void {
  expect(problems.page, 'page errors').toEqual([]);
  expect(problems.console, 'console errors').toEqual([]);
  expect(problems.csp, 'CSP violations').toEqual([]);
}

/**
 * Open the speaker view the way a lecturer does, by pressing S in the lecture window: the pair's
 * key travels in the popup's URL (src/deck/channel/sync.ts). Resolves with the speaker view, ready.
 */
export async function openSpeaker(audience: Page): Promise<Page> {
  const [speaker] = await Promise.all([audience.waitForEvent('popup'), audience.keyboard.press('s')]);
  await speaker.waitForSelector('html[data-ready="1"]', { timeout: 30_000 });
  return speaker;
}
