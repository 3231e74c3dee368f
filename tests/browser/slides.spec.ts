import type { Page } from '@playwright/test';
import { drawsInside, expect, expectClean, open, params, section, slideIds, test } from './fixtures';
import { axe } from './lib/axe';
import { fuzzQueries, type Field } from './lib/fuzz';
// @ts-expect-error: a plain .mjs script without declarations
import { showsFormulas } from '../../scripts/budget.mjs';

const FUZZ_CASES = Number(process.env.FUZZ_CASES ?? 1000);

/**
 * Every slide of the lecture, on one page load each: it opens under its id and draws; one
 * interaction changes it; axe finds no violation in the light and the dark theme; the keyboard
 * alone drives it; 1000 seeded permalinks never break it or show NaN; and a WebGL context loss
 * and restore brings its drawing back.
 */
for (const [n, id] of slideIds().entries()) {
  test(`slide ${id}`, async ({ page, problems }) => {
    test.setTimeout(240_000);
    await open(page, `#/${id}`);
    const s = section(page, id);
    const view = s.locator('.panel-view').first();
    await expect(s).toHaveClass(/present/);
    await expect(s.locator('.mount-error')).toHaveCount(0);
    expect(await drawsInside(page, view), 'the first panel draws').toBe(true);
    // Its formulas at the default state, at every reveal step, come typeset by the build: KaTeX's
    // script is not fetched (and a slide that shows no formula fetches not even KaTeX's stylesheet).
    const katex = await page.evaluate(async () => {
      const d = (
        window as unknown as {
          __deck: {
            typeset(): Promise<void>;
            steps(): number;
            stepTo(s: number): void;
            step(): number | null;
          };
        }
      ).__deck;
      const fetched = (re: RegExp): number =>
        performance.getEntriesByType('resource').filter((e) => re.test(e.name)).length;
      const frames = (): Promise<void> =>
        new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r())));
      await d.typeset();
      const js = [fetched(/\/katex-[^/]*\.js$/)];
      for (let step = 1; step <= d.steps(); step++) {
        d.stepTo(step);
        await frames();
        await d.typeset();
        js.push(fetched(/\/katex-[^/]*\.js$/));
      }
      d.stepTo(0);
      await frames();
      return {
        js,
        step: d.step(),
        css: fetched(/\/katex-[^/]*\.css$/),
        formulas: document.querySelectorAll('section.present .formula').length,
      };
    });
    expect(
      katex.js,
      'KaTeX loaded at the default state, by reveal step: rerun npm run formulas (src/slides/<id>/typeset*.formulas)',
    ).toEqual(katex.js.map(() => 0));
    expect(katex.step, 'back at the first step').toBe(0);
    // budget.mjs counts no KaTeX stylesheet for a slide whose recorded files list no formula (showsFormulas)
    if (!showsFormulas(id))
      expect(
        { formulas: katex.formulas, css: katex.css },
        'no formula shown, no KaTeX stylesheet fetched',
      ).toEqual({ formulas: 0, css: 0 });
    const alt = (await s.locator('.panel-alt').first().textContent()) ?? '';
    expect(alt.length, 'the drawing has a text alternative').toBeGreaterThan(8);
    expect(alt).not.toMatch(/NaN|undefined/);

    // One interaction by mouse.
    const before = JSON.stringify(await params(page));
    const picture = await s.screenshot();
    await interact(page, id);
    await page.waitForTimeout(300);
    const changed = JSON.stringify(await params(page)) !== before || !picture.equals(await s.screenshot());
    expect(changed, 'one interaction changes the state or the picture').toBe(true);
    expect(await s.innerText()).not.toMatch(/\bNaN\b/);

    // Light theme: axe. Then the keyboard alone.
    await page.evaluate(() => (window as unknown as { __deck: { pause(): void } }).__deck.pause());
    expect(await axe(page, id), 'axe, light theme').toEqual([]);
    await byKeyboard(page, id);

    // Dark theme: axe again.
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press('d');
    await expect(page.locator('html')).toHaveAttribute('data-theme', 'dark');
    await page.waitForTimeout(200);
    expect(await axe(page, id), 'axe, dark theme').toEqual([]);

    // Permalinks fuzzed through the URL.
    const spec = (await page.evaluate(() =>
      (window as unknown as { __deck: { spec(): unknown } }).__deck.spec(),
    )) as Record<string, Field>;
    const cases = fuzzQueries(spec, 20261214 + n, FUZZ_CASES);
    const bad = await page.evaluate(
      ({ id, cases }) => {
        const found: string[] = [];
        const s = document.querySelector<HTMLElement>(`section[data-slide="${id}"]`)!;
        cases.forEach((q, i) => {
          history.replaceState(null, '', `#/${id}?${q}`);
          window.dispatchEvent(new PopStateEvent('popstate'));
          if (i % 50 === 0 || i === cases.length - 1) {
            if (/\bNaN\b|undefined|Infinity/.test(s.innerText)) found.push(q);
            if (s.querySelector('.mount-error')) found.push(`mount error: ${q}`);
          }
        });
        return found;
      },
      { id, cases },
    );
    expect(bad, 'permalinks whose slide showed NaN').toEqual([]);
    expect(await drawsInside(page, view), 'still draws after fuzzing').toBe(true);

    // Context loss and restore.
    await page.evaluate(() => {
      const gl = document.querySelector<HTMLCanvasElement>('.gl-canvas')!.getContext('webgl2')!;
      const ext = gl.getExtension('WEBGL_lose_context')!;
      (window as unknown as { __lose: WEBGL_lose_context }).__lose = ext;
      ext.loseContext();
    });
    await page.waitForTimeout(200);
    await page.evaluate(() => (window as unknown as { __lose: WEBGL_lose_context }).__lose.restoreContext());
    await page.waitForTimeout(500);
    expect(await drawsInside(page, view), 'draws again after a context restore').toBe(true);
    problems.console = problems.console.filter((m) => !/CONTEXT_LOST|context lost/i.test(m));
    expectClean(problems);
  });
}

async function interact(page: Page, id: string): Promise<void> {
  const s = section(page, id);
  const handle = s.locator('.handle:visible').first();
  if ((await handle.count()) > 0) {
    const box = (await handle.boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(box.x + box.width / 2 + 30, box.y + box.height / 2 + 20, { steps: 5 });
    await page.mouse.up();
    return;
  }
  const range = s.locator('.slide-body input[type=range]:not(.clock-scrub)').first();
  if ((await range.count()) > 0) {
    await range.focus();
    for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
    return;
  }
  await page.keyboard.press('k');
  await page.waitForTimeout(400);
}

/** Tab from the top of the page to the demo's first control and use it with keys only. */
async function byKeyboard(page: Page, id: string): Promise<void> {
  const before = JSON.stringify(await params(page));
  await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
  let reached = false;
  for (let i = 0; i < 40 && !reached; i++) {
    await page.keyboard.press('Tab');
    reached = await page.evaluate((sel) => {
      const a = document.activeElement as HTMLElement | null;
      if (!a || !a.closest(sel) || a.closest('.slide-toolbar') || a.closest('.clock-bar')) return false;
      return a.matches('.handle, input[type=range], input[type=checkbox], input[type=radio], select');
    }, `section[data-slide="${id}"]`);
  }
  expect(reached, 'Tab reaches a control of the demo').toBe(true);
  const isToggle = await page.evaluate(
    () => (document.activeElement as HTMLInputElement).type === 'checkbox',
  );
  if (isToggle) await page.keyboard.press('Space');
  else {
    await page.keyboard.press('ArrowUp');
    await page.keyboard.press('ArrowRight');
    // A control already at its maximum only moves the other way.
    if (JSON.stringify(await params(page)) === before) {
      await page.keyboard.press('ArrowLeft');
      await page.keyboard.press('ArrowLeft');
      await page.keyboard.press('ArrowDown');
    }
  }
  await page.waitForTimeout(100);
  expect(JSON.stringify(await params(page)), 'the keyboard changed the demo').not.toBe(before);
}
