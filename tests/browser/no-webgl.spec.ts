import { chromiumArgs } from '../../playwright.config';
import { expect, expectClean, open, section, test } from './fixtures';

// A browser with WebGL switched off (by policy or a blacklisted driver).
test.use({
  launchOptions: {
    executablePath: process.env.CHROMIUM_PATH ?? '/usr/bin/chromium',
    args: [...chromiumArgs, '--disable-3d-apis'],
  },
});

test('without WebGL: a clear message and a still picture instead of a blank panel; controls still work', async ({
  page,
  problems,
}) => {
  await open(page, '#/keyframing');
  expect(
    await page.evaluate(() => (window as unknown as { __deck: { hasWebGL(): boolean } }).__deck.hasWebGL()),
  ).toBe(false);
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
  // The note lies under each picture, never over it (space-curve's curves, pros-cons' green grass),
  // on the slide's own background, in the muted text colour (4.5:1 or better there).
  for (const id of ['space-curve', 'pros-cons']) {
    await page.evaluate(
      (id) => (window as unknown as { __deck: { goTo(id: string): Promise<void> } }).__deck.goTo(id),
      id,
    );
    const notes = section(page, id).locator('.no-webgl-message');
    await expect(notes.first()).toBeVisible();
    const overlaps = await section(page, id).evaluate((sec) =>
      [...sec.querySelectorAll<HTMLElement>('.no-webgl-message')].map((n) => {
        const a = n.getBoundingClientRect();
        const v = n.parentElement!.querySelector('.panel-view')!.getBoundingClientRect();
        return a.top < v.bottom - 1 && a.bottom > v.top + 1 && a.left < v.right && a.right > v.left;
      }),
    );
    expect(overlaps.length).toBeGreaterThan(0);
    expect(overlaps.every((o) => !o)).toBe(true);
    const contrast = await notes.first().evaluate((n) => {
      const rgb = (c: string): number[] =>
        c
          .match(/[\d.]+/g)!
          .slice(0, 3)
          .map(Number);
      const lum = (c: number[]): number => {
        const [r, g, b] = c.map((v) =>
          v / 255 <= 0.03928 ? v / 255 / 12.92 : ((v / 255 + 0.055) / 1.055) ** 2.4,
        );
        return 0.2126 * r! + 0.7152 * g! + 0.0722 * b!;
      };
      let el: Element | null = n;
      let bg = 'rgba(0, 0, 0, 0)';
      while (el && /rgba\(.*, 0\)$|transparent/.test(bg)) {
        bg = getComputedStyle(el).backgroundColor;
        el = el.parentElement;
      }
      const [a, b] = [lum(rgb(getComputedStyle(n).color)), lum(rgb(bg))];
      return (Math.max(a, b) + 0.05) / (Math.min(a, b) + 0.05);
    });
    expect(contrast).toBeGreaterThanOrEqual(4.5);
  }
  // The equal-u ticks are in the still picture too: bezier-composite shows them by default, and
  // switching them off takes dark marks off the picture (its panel background is light).
  await page.evaluate(() =>
    (window as unknown as { __deck: { goTo(id: string): Promise<void> } }).__deck.goTo('bezier-composite'),
  );
  const bc = section(page, 'bezier-composite');
  const dark = (): Promise<number> =>
    bc
      .locator('canvas.fallback-2d')
      .first()
      .evaluate((c: HTMLCanvasElement) => {
        const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
        let n = 0;
        for (let i = 0; i < d.length; i += 4) if (d[i]! + d[i + 1]! + d[i + 2]! < 150) n++;
        return n;
      });
  const toggleTicks = bc.getByLabel(/^Ticks at u = 0/);
  await expect(toggleTicks).toBeChecked();
  const withTicks = await dark();
  await toggleTicks.uncheck();
  await expect.poll(dark, { message: 'the ticks are drawn without WebGL' }).toBeLessThan(withTicks);
  expectClean(problems);
});
