import { chromiumArgs } from '../../playwright.config';
import { expect, expectClean, open, section, test } from './fixtures';

// A browser with WebGL switched off (by policy or a blacklisted driver).
test.use({ launchOptions: { executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium', args: [...chromiumArgs, '--disable-3d-apis'] } });

test('without WebGL: a clear message and a still picture instead of a blank panel; controls still work', async ({ page, problems }) => {
  await open(page, '#/keyframing');
  expect(await page.evaluate(() => (window as unknown as { __deck: { hasWebGL(): boolean } }).__deck.hasWebGL())).toBe(false);
  const s = section(page, 'keyframing');
  await expect(s.locator('.no-webgl-message')).toContainText('WebGL is off');
  // The still picture is not blank: it has pixels of more than one colour.
  const colours = await s.locator('canvas.fallback-2d').evaluate((c: HTMLCanvasElement) => {
    const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
    const seen = new Set<number>();
    for (let i = 0; i < d.length; i += 4 * 97) seen.add((d[i]! << 16) | (d[i + 1]! << 8) | d[i + 2]!);
    return seen.size;
  });
  expect(colours).toBeGreaterThan(3);
  await s.locator('.demo-side input[type=range]').first().focus();
  await page.keyboard.press('ArrowRight');
  await expect(s.locator('.demo-side input[type=range]').first()).toHaveValue('4');
  expectClean(problems);
});
