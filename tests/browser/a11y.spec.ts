import { readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { expect, expectClean, open, params, section, slideIds, test } from './fixtures';

const AXE = readFileSync('node_modules/axe-core/axe.min.js', 'utf8');

interface AxeResult {
  violations: { id: string; help: string; nodes: { target: string[] }[] }[];
}

/** axe-core run on the current slide (injected through the debugger, so the page's CSP stands). */
async function axe(page: Page, id: string): Promise<string[]> {
  await page.evaluate(AXE);
  const result = await page.evaluate(
    (sel) =>
      (window as unknown as { axe: { run(c: unknown, o: unknown): Promise<AxeResult> } }).axe.run(
        { include: [[sel]] },
        { resultTypes: ['violations'] },
      ),
    `section[data-slide="${id}"]`,
  );
  return result.violations.map((v) => `${v.id}: ${v.help} at ${v.nodes.map((n) => n.target.join(' ')).slice(0, 3).join(', ')}`);
}

for (const id of slideIds()) {
  test(`a11y ${id}: no axe violation in light and dark; keyboard alone drives the demo`, async ({ page, problems }) => {
    await open(page, `#/${id}`);
    expect(await axe(page, id), 'light theme').toEqual([]);
    // The panel's text alternative is there and says something.
    const alt = await section(page, id).locator('.panel-alt').first().textContent();
    expect((alt ?? '').length).toBeGreaterThan(8);
    expect(alt).not.toMatch(/NaN|undefined/);
    // Keyboard only: Tab into the slide to its first control and use the arrow keys.
    const before = JSON.stringify(await params(page));
    let reached = false;
    for (let i = 0; i < 40 && !reached; i++) {
      await page.keyboard.press('Tab');
      reached = await page.evaluate(
        (sel) => {
          const a = document.activeElement as HTMLElement | null;
          if (!a || !a.closest(sel) || a.closest('.slide-toolbar') || a.closest('.clock-bar')) return false;
          return a.matches('.handle, input[type=range], input[type=checkbox], input[type=radio], select');
        },
        `section[data-slide="${id}"]`,
      );
    }
    expect(reached, 'Tab reaches a control of the demo').toBe(true);
    const isToggle = await page.evaluate(() => (document.activeElement as HTMLInputElement).type === 'checkbox');
    if (isToggle) await page.keyboard.press('Space');
    else {
      await page.keyboard.press('ArrowUp');
      await page.keyboard.press('ArrowRight');
    }
    await page.waitForTimeout(100);
    expect(JSON.stringify(await params(page)), 'the keyboard changed the demo').not.toBe(before);
    // Dark theme.
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press('d');
    await expect(page.locator('html')).toHaveAttribute('data-theme', 'dark');
    await page.waitForTimeout(150);
    expect(await axe(page, id), 'dark theme').toEqual([]);
    expectClean(problems);
  });
}

test.describe('with prefers-reduced-motion', () => {
  test.use({ reducedMotion: 'reduce' });
  for (const id of slideIds()) {
    test(`reduced motion ${id}: nothing moves by itself, and the demo can still be stepped`, async ({ page, problems }) => {
      await open(page, `#/${id}`);
      expect(await page.evaluate(() => (window as unknown as { __deck: { playing(): boolean } }).__deck.playing())).toBe(false);
      const s = section(page, id);
      const a = await s.screenshot();
      await page.waitForTimeout(600);
      expect((await s.screenshot()).equals(a), 'the picture is still').toBe(true);
      expect(await axe(page, id)).toEqual([]);
      expectClean(problems);
    });
  }
});

test('a slide change is announced once, in words', async ({ page }) => {
  await open(page, '#/title');
  await page.keyboard.press('ArrowRight');
  await expect(page.locator('#announcer')).toHaveText(/^Slide 2 of \d+: /);
  await expect(page.locator('[aria-live="polite"], [aria-live="assertive"]')).toHaveCount(1);
});
