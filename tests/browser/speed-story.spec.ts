import { sineEase, sketchScore } from '../../src/math';
import { expect, expectClean, open, params, section, test } from './fixtures';

/**
 * The acceleration story on screen (issue 17), one page load across the speed slides: the sine ease's
 * sketch of v(t) is scored at the reveal, its a(t) steps then read +π²/2, its α axis is in multiples
 * of π; the parabolic ease's a axis ranges itself for a small t1; the designer pins v(0) = 0; the
 * table's position error against N; Newton–Raphson lists its steps.
 */
test('speed slides: labelled jumps after the reveal, an a axis that ranges itself, the designer, Newton', async ({ page, problems }) => {
  test.setTimeout(120_000);
  await open(page, '#/sine-ease');
  const sine = section(page, 'sine-ease');
  await expect(sine.locator('.tick-x', { hasText: '−π/2' })).toHaveCount(1);
  const labels = sine.locator('.jump-label');
  await expect(labels.first()).toBeHidden();
  // Sketch v(t) first: the middle point from v = 1 up to 1.5 by keyboard (10 steps of 0.05), then reveal.
  const mid = sine.getByRole('slider', { name: 'your v at t = 0.5' });
  await mid.focus();
  for (let i = 0; i < 10; i++) await page.keyboard.press('ArrowUp');
  await expect.poll(async () => ((await params(page)) as { sketch?: number[][] } | null)?.sketch?.[2]?.[1]).toBeCloseTo(1.5, 9);
  await sine.getByRole('button', { name: 'Reveal the answer' }).click();
  await expect(labels).toHaveText(['+π²/2', '+π²/2']);
  const score = sketchScore([[0, 1], [0.25, 1], [0.5, 1.5], [0.75, 1], [1, 1]], (t) => sineEase.velocity(t));
  await expect(sine.locator('.predict-verdict')).toContainText(
    `RMS error ${score.rms.toFixed(2)} = ${((100 * score.rms) / (Math.PI / 2)).toFixed(0)} % of the peak π/2`,
  );

  await page.evaluate(() => (location.hash = '#/parabolic-ease'));
  const para = section(page, 'parabolic-ease');
  await expect(para).toHaveClass(/present/);
  // t1 from 0.30 to 0.05 by keyboard on its slider: 25 steps of 0.01 down.
  const t1 = para.getByRole('slider', { name: /^t1/ }).first();
  await t1.focus();
  for (let i = 0; i < 25; i++) await page.keyboard.press('ArrowLeft');
  await expect.poll(async () => ((await params(page)) as { t1?: number } | null)?.t1).toBe(0.05);
  // A = v0/t1 = 24.24: the a axis grows to ±30 (a tick at 20), from the default ±10.
  await expect(para.locator('.plot').filter({ hasText: 'a(t)' }).locator('.tick-y', { hasText: /^20$/ })).toHaveCount(1);

  await page.evaluate(() => (location.hash = '#/speed-curve-designer'));
  const designer = section(page, 'speed-curve-designer');
  await expect(designer).toHaveClass(/present/);
  await expect(designer.locator('.readout-value').first()).toContainText('v(0) = 0.00');
  await designer.locator('.designer-preset select').selectOption('easeInOutQuad');
  await expect.poll(async () => ((await params(page)) as { pts?: number[][] } | null)?.pts?.length).toBe(7);

  // The table's error in position against N: three lines, and at N = 10 the lecture's lookup is off by
  // 6.0 cm, one Newton step from it by 4.0 mm (positionErrors, tests/math/position-error.test.ts).
  await page.evaluate(() => (location.hash = '#/arc-length-table'));
  const table = section(page, 'arc-length-table');
  await expect(table).toHaveClass(/present/);
  await expect(table.locator('.plot .legend li')).toContainText(['length L − L_N', 'position, linear lookup', 'position, + 1 Newton step', 'precise']);
  await expect(table.locator('.readout-line', { hasText: 'Position off by' })).toContainText('N = 10: 6.0 × 10⁻² m');
  await expect(table.locator('.readout-line', { hasText: 'After one Newton step' })).toContainText('4.0 × 10⁻³ m');

  await page.evaluate(() => (location.hash = '#/arc-length-lookup'));
  const lookup = section(page, 'arc-length-lookup');
  await expect(lookup).toHaveClass(/present/);
  await lookup.getByRole('radio', { name: 'Newton–Raphson' }).check();
  await lookup.getByRole('button', { name: 'Finish' }).click();
  await expect(lookup.locator('.arc-step')).toContainText('Newton from the linear u');
  expectClean(problems);
});
