import {
  currentSlide,
  expect,
  expectClean,
  memory,
  open,
  openSpeaker,
  params,
  section,
  test,
} from './fixtures';

test('a mouse drag moves a key and redraws its curve; the permalink follows', async ({ page, problems }) => {
  await open(page, '#/keyframing');
  const s = section(page, 'keyframing');
  const handle = s.locator('.handle').first();
  const before = (await params(page)) as { keys: number[][] };
  const view = s.locator('.panel-view');
  const shot = await view.screenshot();
  const box = (await handle.boundingBox())!;
  await page.mouse.move(box.x + 11, box.y + 11);
  await page.mouse.down();
  await page.mouse.move(box.x + 71, box.y - 29, { steps: 6 });
  await page.mouse.up();
  const after = (await params(page)) as { keys: number[][] };
  expect(after.keys[0]![0]!).toBeGreaterThan(before.keys[0]![0]! + 0.05);
  expect(after.keys[0]![1]!).toBeGreaterThan(before.keys[0]![1]! + 0.05);
  expect((await view.screenshot()).equals(shot)).toBe(false);
  await expect
    .poll(() => page.evaluate(() => location.hash), { timeout: 3000 })
    .toMatch(/^#\/keyframing\?keys=/);
  expectClean(problems);
});

test('the keyboard moves a handle and updates its aria-valuetext; Ctrl+Z undoes it', async ({
  page,
  problems,
}) => {
  await open(page, '#/keyframing');
  const handle = section(page, 'keyframing').locator('.handle').nth(1);
  await expect(handle).toHaveAttribute('aria-label', 'key 2');
  const text0 = await handle.getAttribute('aria-valuetext');
  await handle.focus();
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('Shift+ArrowRight');
  const text1 = await handle.getAttribute('aria-valuetext');
  expect(text1).not.toBe(text0);
  expect(text1).toBe('key 2 at (-0.55, 0.47)');
  await page.keyboard.press('Control+z');
  await expect(handle).toHaveAttribute('aria-valuetext', 'key 2 at (-0.75, 0.47)');
  expect(await currentSlide(page)).toBe('keyframing');
  expectClean(problems);
});

test('Reset puts the demo back to its defaults', async ({ page, problems }) => {
  await open(page, '#/keyframing?inbetweens=7&onion=0');
  expect(await params(page)).toMatchObject({ inbetweens: 7, onion: false });
  await section(page, 'keyframing').getByRole('button', { name: 'Reset' }).click();
  expect(await params(page)).toMatchObject({ inbetweens: 3, onion: true });
  expectClean(problems);
});

test('a permalink reload restores the state exactly', async ({ page, problems }) => {
  await open(page, '#/keyframing?inbetweens=5&keys=-1.2,0;-0.5,0.5;0,0;0.5,0.5;1.2,0');
  const p = (await params(page)) as { inbetweens: number; keys: number[][] };
  expect(p.inbetweens).toBe(5);
  expect(p.keys).toEqual([
    [-1.2, 0],
    [-0.5, 0.5],
    [0, 0],
    [0.5, 0.5],
    [1.2, 0],
  ]);
  await expect(section(page, 'keyframing').locator('.demo-side input[type=range]').first()).toHaveValue('5');
  await page.reload();
  await page.waitForSelector('html[data-ready="1"]');
  expect(await params(page)).toEqual(p);
  expectClean(problems);
});

test('hostile permalinks fall back to defaults field by field', async ({ page, problems }) => {
  await open(
    page,
    `#/keyframing?inbetweens=1e309&onion=%E0%A4%A&keys=NaN,1;2&__proto__=x&${'a'.repeat(20000)}`,
  );
  expect(await params(page)).toMatchObject({ inbetweens: 3, onion: true });
  await open(page, '#/keyframing?inbetweens=99');
  expect(await params(page)).toMatchObject({ inbetweens: 12 });
  expectClean(problems);
});

test('two windows mirror a drag through BroadcastChannel (speaker view and projector)', async ({
  context,
  problems,
}) => {
  const audience = await context.newPage();
  await open(audience, '#/keyframing');
  const speaker = await openSpeaker(audience);
  await expect(speaker.locator('.notes-body')).toContainText('in-betweens');
  await expect(speaker.locator('.speaker-next')).not.toBeEmpty();
  const handle = section(speaker, 'keyframing').locator('.handle').first();
  await handle.focus();
  await speaker.keyboard.press('Shift+ArrowUp');
  const moved = (await params(speaker)) as { keys: number[][] };
  await expect
    .poll(async () => ((await params(audience)) as { keys: number[][] }).keys[0])
    .toEqual(moved.keys[0]);
  // And the slide follows the other way.
  await audience.keyboard.press('ArrowLeft');
  await expect.poll(() => currentSlide(speaker)).toBe('title');
  expectClean(problems);
});

test('a WebGL context lost: still pictures and a note meanwhile; restored: the drawing comes back without reload', async ({
  page,
  problems,
}) => {
  await open(page, '#/keyframing');
  const view = section(page, 'keyframing').locator('.panel-view');
  await page.evaluate(() => {
    const gl = document.querySelector<HTMLCanvasElement>('.gl-canvas')!.getContext('webgl2')!;
    (window as unknown as { __lose: WEBGL_lose_context }).__lose = gl.getExtension('WEBGL_lose_context')!;
    (window as unknown as { __lose: WEBGL_lose_context }).__lose.loseContext();
  });
  // Lost (for good, as far as anyone knows yet): a Canvas 2D picture of the same slide, and why.
  const s = section(page, 'keyframing');
  await expect(s.locator('.webgl-lost-message')).toContainText('The graphics context was lost');
  const colours = await s
    .locator('canvas.fallback-2d')
    .first()
    .evaluate((c: HTMLCanvasElement) => {
      const d = c.getContext('2d')!.getImageData(0, 0, c.width, c.height).data;
      const seen = new Set<number>();
      for (let i = 0; i < d.length; i += 4 * 97) seen.add((d[i]! << 16) | (d[i + 1]! << 8) | d[i + 2]!);
      return seen.size;
    });
  expect(colours).toBeGreaterThan(3);
  // The note sits under the picture, not over it.
  const [note, pic] = [
    await s.locator('.webgl-lost-message').first().boundingBox(),
    await view.first().boundingBox(),
  ];
  expect(note!.y).toBeGreaterThanOrEqual(pic!.y + pic!.height - 1);
  await page.evaluate(() => (window as unknown as { __lose: WEBGL_lose_context }).__lose.restoreContext());
  await expect(s.locator('.webgl-lost-message')).toHaveCount(0);
  await expect(s.locator('.panel-view > canvas.fallback-2d')).toHaveCount(0);
  await page.waitForTimeout(800);
  await page.keyboard.press('l'); // step the clock: a redraw
  await page.waitForTimeout(300);
  const withCanvas = await view.screenshot();
  await page.evaluate(() =>
    document.querySelector<HTMLElement>('.gl-canvas')!.style.setProperty('visibility', 'hidden'),
  );
  expect((await view.screenshot()).equals(withCanvas)).toBe(false);
  expect(problems.page).toEqual([]);
});

test('100 mount and unmount cycles leave geometries and textures at baseline', async ({ page, problems }) => {
  test.setTimeout(120_000);
  await open(page, '#/title');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowLeft');
  await page.waitForTimeout(400); // the title has drawn, so its geometry is on the GPU
  const baseline = await memory(page);
  expect(baseline.geometries).toBeGreaterThan(0);
  for (let i = 0; i < 100; i++) await page.keyboard.press(i % 2 === 0 ? 'ArrowRight' : 'ArrowLeft');
  await page.waitForTimeout(400);
  expect(await currentSlide(page)).toBe('title');
  expect(await memory(page)).toEqual(baseline);
  expectClean(problems);
});
