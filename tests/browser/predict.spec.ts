import { expect, expectClean, open, params, section, test } from './fixtures';

/** Predict, then reveal (kit/predict.ts): the student answers first, the answer comes on Reveal or →. */
for (const mode of ['deck', 'embed'] as const) {
  test(`predict then reveal, ${mode}: a choice, the Reveal button, the verdict, the permalink`, async ({ page, problems }) => {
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
      return [...b.querySelectorAll('.bc-conditions .katex')].map((k) => Math.max(0, k.getBoundingClientRect().right - r.right, r.left - k.getBoundingClientRect().left));
    });
    expect(past).toEqual([0, 0]);
    // Changing the prediction after the reveal updates the verdict.
    await box.getByLabel('anywhere: the joint is always smooth').check();
    await expect(box.locator('.predict-verdict')).toContainText('Not quite');
    await expect.poll(() => page.evaluate(() => location.hash), { timeout: 3000 }).toContain('guess=anywhere');
    expectClean(problems);
  });
}

test('in the deck, → reveals the answer as the Reveal button does, and ← hides it again', async ({ page, problems }) => {
  await open(page, '#/bezier-composite');
  const answer = section(page, 'bezier-composite').locator('.predict-answer');
  await expect(answer).toBeHidden();
  await page.keyboard.press('ArrowRight');
  await expect(answer).toBeVisible();
  await page.keyboard.press('ArrowLeft');
  await expect(answer).toBeHidden();
  expectClean(problems);
});
