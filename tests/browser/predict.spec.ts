import { readFileSync } from 'node:fs';
import { expect, expectClean, open, params, section, test } from './fixtures';

/** Predict, then reveal (kit/predict.ts): the student answers first, the answer comes on Reveal or →. */
for (const mode of ['deck', 'embed'] as const) {
  test(`predict then reveal, ${mode}: a choice, the Reveal button, the verdict, the permalink`, async ({
    page,
    problems,
  }) => {
    await open(page, '#/bezier-composite', mode === 'embed' ? '?embed' : '');
    const s = section(page, 'bezier-composite');
    const box = s.locator('.predict');
    await expect(box.locator('.predict-question')).toHaveText('Where must p3 and p5 be for a smooth joint?');
    await expect(box.locator('.predict-answer')).toBeHidden();
    // The "not answered yet" option is never offered.
    await expect(box.locator('input[type=radio]')).toHaveCount(3);
    await box.getByLabel('on one line through p4', { exact: true }).check();
    expect(await params(page)).toMatchObject({ guess: 'collinear' });
    await box.getByRole('button', { name: 'Reveal the answer' }).click();
    await expect(box.locator('.predict-answer')).toBeVisible();
    await expect(box.getByRole('button', { name: 'Reveal the answer' })).toBeHidden();
    await expect(box.locator('.predict-verdict')).toContainText('Right for the slope');
    // the answer's G1 and C1 conditions stay inside the box (they wrap rather than run past it)
    const past = await box.evaluate((b) => {
      const r = b.getBoundingClientRect();
      return [...b.querySelectorAll('.bc-conditions .katex')].map((k) =>
        Math.max(0, k.getBoundingClientRect().right - r.right, r.left - k.getBoundingClientRect().left),
      );
    });
    expect(past).toEqual([0, 0]);
    // Changing the prediction after the reveal updates the verdict.
    await box.getByLabel('anywhere: the joint is always smooth').check();
    await expect(box.locator('.predict-verdict')).toContainText('Not quite');
    await expect
      .poll(() => page.evaluate(() => location.hash), { timeout: 3000 })
      .toContain('guess=anywhere');
    expectClean(problems);
  });
}

test('in the deck, → reveals the answer as the Reveal button does, and ← hides it again', async ({
  page,
  problems,
}) => {
  await open(page, '#/bezier-composite');
  const answer = section(page, 'bezier-composite').locator('.predict-answer');
  await expect(answer).toBeHidden();
  await page.keyboard.press('ArrowRight');
  await expect(answer).toBeVisible();
  await page.keyboard.press('ArrowLeft');
  await expect(answer).toBeHidden();
  expectClean(problems);
});

test('an embed steps without reveal.js: → ← Space PageDown PageUp and Back/Next, its layout, and its help (?)', async ({
  page,
  problems,
}) => {
  const fetched: string[] = [];
  page.on('request', (r) => fetched.push(r.url()));
  await open(page, '#/bezier-composite', '?embed');
  expect(
    fetched.filter((u) => /reveal/i.test(u)),
    'reveal.js or reveal.css fetched by an embed',
  ).toEqual([]);
  const s = section(page, 'bezier-composite');
  const answer = s.locator('.predict-answer');
  const where = page.locator('.step-where');
  const shown = async (on: boolean): Promise<void> => {
    await (on ? expect(answer).toBeVisible() : expect(answer).toBeHidden());
    await expect(where).toHaveText(on ? 'step 2 of 2' : 'step 1 of 2');
    await expect(s.locator('.fragment')).toHaveClass(
      on ? 'fragment step-marker visible current-fragment' : 'fragment step-marker',
    );
    await expect(s).toHaveAttribute('data-fragment', on ? '0' : '-1');
  };
  await shown(false);
  await page.keyboard.press('ArrowLeft'); // nothing before the first step
  await shown(false);
  for (const [on, off] of [
    ['ArrowRight', 'ArrowLeft'],
    ['Space', 'Shift+Space'],
    ['PageDown', 'PageUp'],
    ['ArrowDown', 'ArrowUp'],
  ]) {
    await page.keyboard.press(on!);
    await shown(true);
    await page.keyboard.press(on!); // nothing after the last step
    await shown(true);
    await page.keyboard.press(off!);
    await shown(false);
  }
  await page.getByRole('button', { name: 'Next step' }).click();
  await shown(true);
  await expect(page.getByRole('button', { name: 'Next step' })).toBeDisabled();
  await page.getByRole('button', { name: 'Back one step' }).click();
  await shown(false);
  // reveal's layout: the 1920x1080 slide scaled by min(w, h) * (1 - 0.02) / size, in hundredths, centred
  const box = async (): Promise<{ x: number; y: number; width: number; height: number }> =>
    page.locator('.reveal .slides').evaluate((e) => {
      const { x, y, width, height } = e.getBoundingClientRect();
      return { x, y, width, height };
    });
  const scale = Math.round(Math.min((1280 * 0.98) / 1920, (720 * 0.98) / 1080) * 100) / 100;
  expect(await box()).toEqual({
    x: (1280 - 1920 * scale) / 2,
    y: (720 - 1080 * scale) / 2,
    width: 1920 * scale,
    height: 1080 * scale,
  });
  // a narrow frame reflows (native size, no transform), and back
  await page.setViewportSize({ width: 760, height: 428 });
  await expect(page.locator('html')).toHaveClass(/layout-reflow/);
  expect(await page.locator('.reveal .slides').evaluate((e) => e.style.transform)).toBe('');
  await page.setViewportSize({ width: 1280, height: 720 });
  await expect(page.locator('html')).not.toHaveClass(/layout-reflow/);
  await expect.poll(box).toEqual({
    x: (1280 - 1920 * scale) / 2,
    y: (720 - 1080 * scale) / 2,
    width: 1920 * scale,
    height: 1080 * scale,
  });
  // the help lists the embed's keys only, and Esc closes it with the focus back where it was
  await page.keyboard.press('Shift+Slash');
  const help = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
  await expect(help).toBeVisible();
  const keys = await help.locator('table.deck-help tbody tr td:first-child').allTextContents();
  expect(keys.join(' , ')).toContain('PageDown');
  expect(keys).toContain('Esc');
  expect(keys.join(' , ')).not.toMatch(/\bO\b|Home|\bG\b|\bS\b/);
  await expect(help.locator('.help-study a')).toHaveAttribute('href', /\?view=study#\/bezier-composite$/);
  await expect(help.getByRole('button', { name: 'Close (Esc)' })).toBeFocused();
  await page.evaluate(readFileSync('node_modules/axe-core/axe.min.js', 'utf8'));
  const violations = await page.evaluate(async () => {
    const r = await (
      window as unknown as { axe: { run(c: unknown, o: unknown): Promise<{ violations: { id: string }[] }> } }
    ).axe.run({ include: [['.r-overlay-help']] }, { resultTypes: ['violations'] });
    return r.violations.map((v) => v.id);
  });
  expect(violations, 'axe on the help').toEqual([]);
  await page.keyboard.press('ArrowRight'); // keys go to the help while it is open
  await shown(false);
  await page.keyboard.press('Escape');
  await expect(help).toHaveCount(0);
  await page.keyboard.press('ArrowRight');
  await shown(true);
  expectClean(problems);
});
