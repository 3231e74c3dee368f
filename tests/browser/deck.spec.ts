import { currentSlide, drawsInside, expect, expectClean, glContexts, open, section, slideIds, test } from './fixtures';

const ids = slideIds();

test('the deck loads at #/title with no console error, page error or CSP violation', async ({ page, problems }) => {
  await open(page, '#/title');
  await expect(page.locator('.title-main')).toHaveText('Keyframing by Interpolation');
  expect(await currentSlide(page)).toBe('title');
  expect(await drawsInside(page, section(page, 'title').locator('.panel-view'))).toBe(true);
  expectClean(problems);
});

test('a deep link opens its slide, and reload keeps it', async ({ page, problems }) => {
  await open(page, '#/keyframing');
  expect(await currentSlide(page)).toBe('keyframing');
  await expect(section(page, 'keyframing')).toHaveClass(/present/);
  await page.reload();
  await page.waitForSelector('html[data-ready="1"]');
  expect(await currentSlide(page)).toBe('keyframing');
  expectClean(problems);
});

test('the keyboard turns slides and updates the hash; back and forward work', async ({ page, problems }) => {
  await open(page, '#/title');
  await page.keyboard.press('ArrowRight');
  await expect(page).toHaveURL(new RegExp(`#/${ids[1]}$`));
  expect(await currentSlide(page)).toBe(ids[1]);
  await page.keyboard.press('ArrowLeft');
  await expect(page).toHaveURL(/#\/title$/);
  await page.keyboard.press('End');
  await expect(page).toHaveURL(new RegExp(`#/${ids[ids.length - 1]}$`));
  await page.keyboard.press('Home');
  await expect(page).toHaveURL(/#\/title$/);
  await page.keyboard.press('PageDown');
  await expect(page).toHaveURL(new RegExp(`#/${ids[1]}$`));
  await page.goBack();
  await expect(page).toHaveURL(/#\/title$/);
  await expect.poll(() => currentSlide(page)).toBe('title');
  await page.goForward();
  await expect.poll(() => currentSlide(page)).toBe(ids[1]);
  expectClean(problems);
});

test('an unknown or malformed hash falls back to the first slide without an error', async ({ page, problems }) => {
  for (const hash of ['#/no-such-slide', '#/%E0%A4%A', '#/../../etc', '#/title?keys=%%%&__proto__=1']) {
    await open(page, hash);
    expect(await currentSlide(page)).toBe('title');
  }
  expectClean(problems);
});

test('a key a focused control uses does not also turn the slide', async ({ page, problems }) => {
  await open(page, '#/keyframing');
  await section(page, 'keyframing').locator('input[type=range]').first().focus();
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('Home');
  expect(await currentSlide(page)).toBe('keyframing');
  await section(page, 'keyframing').locator('.handle').first().focus();
  await page.keyboard.press('ArrowRight');
  expect(await currentSlide(page)).toBe('keyframing');
  expectClean(problems);
});

test('embed mode shows one slide, without deck chrome, with a link to the full lecture', async ({ page, problems }) => {
  await open(page, '#/keyframing', '?embed');
  await expect(page.locator('section[data-slide]')).toHaveCount(1);
  await expect(page.locator('.reveal .controls')).toBeHidden();
  const link = page.locator('a.open-full');
  await expect(link).toHaveText('open in the full lecture');
  expect(await link.getAttribute('href')).toMatch(/#\/keyframing$/);
  expect(await link.getAttribute('href')).not.toContain('embed');
  expect(await drawsInside(page, page.locator('.panel-view').first())).toBe(true);
  expectClean(problems);
});

test('50 slide changes leave one WebGL context', async ({ page, problems }) => {
  test.setTimeout(120_000);
  await open(page, '#/title');
  for (let i = 0; i < 50; i++) {
    await page.keyboard.press(i % 10 < 5 ? 'ArrowRight' : 'ArrowLeft');
  }
  await page.waitForTimeout(200);
  expect(await glContexts(page)).toBe(1);
  expectClean(problems);
});

test('on a portrait phone the slide is shown (not reveal\'s scroll view), panels stacked, and it draws', async ({ page, problems }) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await open(page, '#/keyframing');
  await expect(page.locator('html')).toHaveClass(/portrait/);
  await expect(section(page, 'keyframing')).toHaveClass(/present/);
  expect(await currentSlide(page)).toBe('keyframing');
  expect(await drawsInside(page, section(page, 'keyframing').locator('.panel-view').first())).toBe(true);
  await page.keyboard.press('ArrowRight');
  await expect(page).toHaveURL(/#\/keys-as-points$/);
  expectClean(problems);
});
