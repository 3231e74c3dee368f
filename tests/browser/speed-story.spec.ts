import type { Locator, Page } from '@playwright/test';
import { catmullRomSpline, moveAlong, sineEase, sketchScore } from '../../src/math';
import { ARC_KEYS } from '../math/arc-keys';
import { expect, expectClean, open, params, section, test } from './fixtures';

/** The centre of an element on screen. */
async function centre(l: Locator): Promise<[number, number]> {
  const b = (await l.boundingBox())!;
  return [b.x + b.width / 2, b.y + b.height / 2];
}

/** The clock's t as the clock bar's scrub holds it (steps of 0.001). */
async function clockT(bar: Locator): Promise<number> {
  return Number(await bar.locator('.clock-scrub').inputValue());
}

async function drag(
  page: Page,
  from: readonly [number, number],
  to: readonly [number, number],
): Promise<void> {
  await page.mouse.move(from[0], from[1]);
  await page.mouse.down();
  await page.mouse.move(to[0], to[1], { steps: 12 });
  await page.mouse.up();
}

/**
 * The acceleration story on screen (issue 17), one page load across the speed slides: the sine ease's
 * sketch of v(t) is scored at the reveal, its a(t) steps then read +π²/2, its α axis is in multiples
 * of π; the parabolic ease's a axis ranges itself for a small t1; the designer pins v(0) = 0; the
 * table's position error against N; Newton–Raphson lists its steps; then scrubbing: the object and
 * plot cursors of speed-pipeline and sine-ease set t (kit/scrub.ts).
 */
test('speed slides: labelled jumps after the reveal, an a axis that ranges itself, the designer, Newton, scrubbing', async ({
  page,
  problems,
}) => {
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
  await expect
    .poll(async () => ((await params(page)) as { sketch?: number[][] } | null)?.sketch?.[2]?.[1])
    .toBeCloseTo(1.5, 9);
  await sine.getByRole('button', { name: 'Reveal the answer' }).click();
  await expect(labels).toHaveText(['+π²/2', '+π²/2']);
  const score = sketchScore(
    [
      [0, 1],
      [0.25, 1],
      [0.5, 1.5],
      [0.75, 1],
      [1, 1],
    ],
    (t) => sineEase.velocity(t),
  );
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
  await expect(
    para.locator('.plot').filter({ hasText: 'a(t)' }).locator('.tick-y', { hasText: /^20$/ }),
  ).toHaveCount(1);

  await page.evaluate(() => (location.hash = '#/speed-curve-designer'));
  const designer = section(page, 'speed-curve-designer');
  await expect(designer).toHaveClass(/present/);
  await expect(designer.locator('.readout-value').first()).toContainText('v(0) = 0.00');
  await designer.locator('.designer-preset select').selectOption('easeInOutQuad');
  await expect.poll(async () => ((await params(page)) as { pts?: number[][] } | null)?.pts?.length).toBe(7);

  // The table's error in position against N: three lines, and at N = 10 the lecture's lookup is off by
  // 6.0 cm, one Newton step from it by 4.0 mm (positionErrors, tests/math/position-error.test.ts).
  await page.evaluate(() => (location.hash = '#/arc-length-table'));
  const arcTable = section(page, 'arc-length-table');
  await expect(arcTable).toHaveClass(/present/);
  await expect(arcTable.locator('.plot .legend li')).toContainText([
    'length L − L_N',
    'position, linear lookup',
    'position, + 1 Newton step',
    'precise',
  ]);
  await expect(arcTable.locator('.readout-line', { hasText: 'Position off by' })).toContainText(
    'N = 10: 6.0 × 10⁻² m',
  );
  await expect(arcTable.locator('.readout-line', { hasText: 'After one Newton step' })).toContainText(
    '4.0 × 10⁻³ m',
  );

  await page.evaluate(() => (location.hash = '#/arc-length-lookup'));
  const lookup = section(page, 'arc-length-lookup');
  await expect(lookup).toHaveClass(/present/);
  await lookup.getByRole('radio', { name: 'Newton–Raphson' }).check();
  await lookup.getByRole('button', { name: 'Finish' }).click();
  await expect(lookup.locator('.arc-step')).toContainText('Newton from the linear u');

  // Scrub anything (item 5): on speed-pipeline the point P is dragged to where src/math puts P at
  // t = 0.7 (the screen mapping read off two key handles, independent of the scrub code), and t, the
  // drawn point and the chain's numbers follow; the table's cursor is dragged to s/L = 0.8 and t*
  // becomes the sine ease's inverse acos(1 − 2·0.8)/π. On sine-ease a plot cursor takes ←/→, Shift,
  // Home/End while focused, and the slide does not turn.
  await page.evaluate(() => (location.hash = '#/speed-pipeline?profile=ease'));
  await expect(section(page, 'speed-pipeline')).toHaveClass(/present/);
  await expect.poll(async () => ((await params(page)) as { profile?: string } | null)?.profile).toBe('ease');
  const pipe = section(page, 'speed-pipeline');
  const bar = pipe.locator('.clock-bar');
  const object = pipe.getByRole('slider', { name: /the point P/ });
  const table = pipe.getByRole('slider', { name: /arc-length table/ });
  // Targets of 52 × 52 and 44 × full height slide pixels: 44 CSS px and more on a projector at 1080p
  // (the reflowing phone layout widens them to 44 CSS px: scrub.css).
  const zoom = (await pipe.boundingBox())!.width / 1920;
  for (const s of [object, table]) {
    const b = (await s.boundingBox())!;
    expect(Math.min(b.width, b.height)).toBeGreaterThanOrEqual(44 * zoom - 0.5);
  }
  // World → screen from keys 1 and 5 (the panel keeps x and y at one scale, y up).
  const k1 = await centre(pipe.getByRole('slider', { name: 'key 1' }));
  const k5 = await centre(pipe.getByRole('slider', { name: 'key 5' }));
  const [a, b] = [ARC_KEYS[0]!, ARC_KEYS[4]!];
  const scale = (k5[0] - k1[0]) / (b[0]! - a[0]!);
  const screen = (p: readonly number[]): [number, number] => [
    k1[0] + (p[0]! - a[0]!) * scale,
    k1[1] - (p[1]! - a[1]!) * scale,
  ];
  const motion = moveAlong(catmullRomSpline(ARC_KEYS), sineEase, { samples: 20 });

  // Start from t = 0.5, where P is clear of every key: a key's handle and its touch area lie above the
  // object (the keys are the state), so a press beside a key takes the key.
  const clearOfKeys = Math.min(
    ...ARC_KEYS.map((k) =>
      Math.hypot(...([0, 1] as const).map((i) => screen(motion(0.5))[i] - screen(k)[i])),
    ),
  );
  expect(clearOfKeys).toBeGreaterThan(40);
  await bar.locator('.clock-scrub').fill('0.5'); // the clock bar's scrub pauses
  await expect(object).toHaveAttribute('aria-valuenow', '0.50');
  const target = screen(motion(0.7));
  await drag(page, await centre(object), target);
  const t = await clockT(bar);
  expect(Math.abs(t - 0.7)).toBeLessThan(0.004); // a pixel of the path is about 0.002 of t here
  await expect(object).toHaveAttribute('aria-valuenow', t.toFixed(2));
  // The object is drawn where src/math puts P at the scrubbed t: within 2 px of the pointer.
  const [ox, oy] = await centre(object);
  expect(Math.hypot(ox - target[0], oy - target[1])).toBeLessThan(2);
  const p = motion(t);
  const typeset = (v: number): string => v.toFixed(2).replace('-', '−').replace('.', '\\.'); // KaTeX's minus
  await expect(pipe.locator('.arc-chain')).toContainText(
    new RegExp(`\\(\\s*${typeset(p[0]!)}\\s*,\\s*${typeset(p[1]!)}\\s*\\)`),
  );

  // A key on a slider while the clock plays pauses it, as a drag does (a drag of a moving target would
  // race the clock). Then the table's cursor: s*/L = 0.8 on its x axis (the view spans s/L from 0 to 1).
  await page.evaluate(() => (window as unknown as { __deck: { play(): void } }).__deck.play());
  await expect(bar.locator('.clock-play')).toHaveAttribute('aria-label', 'Pause (K)');
  await table.press('ArrowRight');
  await expect(bar.locator('.clock-play')).toHaveAttribute('aria-label', 'Play (K)');
  const view = (await table.locator('xpath=ancestor::*[contains(@class, "panel-view")][1]').boundingBox())!;
  const [tx, ty] = await centre(table);
  await drag(page, [tx, ty], [view.x + 0.8 * view.width, ty]);
  const want = Math.acos(1 - 2 * 0.8) / Math.PI; // s(t) = (1 − cos πt)/2 = 0.8
  expect(Math.abs((await clockT(bar)) - want)).toBeLessThan(0.005);

  await page.evaluate(() => (location.hash = '#/sine-ease'));
  const sine2 = section(page, 'sine-ease');
  await expect(sine2).toHaveClass(/present/);
  const sbar = sine2.locator('.clock-bar');
  const cursor = sine2.getByRole('slider', { name: /cursor of v\(t\)/ });
  await cursor.focus();
  await page.keyboard.press('End');
  expect(await clockT(sbar)).toBe(1);
  await page.keyboard.press('Home');
  for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowRight');
  await page.keyboard.press('Shift+ArrowRight');
  expect(await clockT(sbar)).toBeCloseTo(0.13, 6);
  await expect(cursor).toHaveAttribute('aria-valuenow', '0.13');
  expect(
    await page.evaluate(() => (window as unknown as { __deck: { slide(): string } }).__deck.slide()),
  ).toBe('sine-ease');
  expectClean(problems);
});
