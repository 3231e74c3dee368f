import {
  currentSlide,
  drawsInside,
  expect,
  expectClean,
  glContexts,
  open,
  section,
  slideIds,
  test,
} from './fixtures';
import { noticeProblems } from './lib/notice-place';

const ids = slideIds();

test('the deck loads at #/title with no console error, page error or CSP violation', async ({
  page,
  problems,
}) => {
  await open(page, '#/title');
  await expect(page.locator('.title-main')).toHaveText('Keyframing by Interpolation');
  expect(await currentSlide(page)).toBe('title');
  expect(await drawsInside(page, section(page, 'title').locator('.panel-view'))).toBe(true);
  // reveal.js is a chunk of its own (deck/present/reveal-runtime.ts); its stylesheet is first in the
  // cascade, before the deck's, which win ties over it as when the entry imported it
  const sheets = await page.evaluate(() =>
    [...document.querySelectorAll('head link[rel="stylesheet"], head style')].map((e) =>
      e.matches('style[data-reveal-css]') ? 'reveal' : e.tagName,
    ),
  );
  expect(sheets[0]).toBe('reveal');
  expect(sheets.filter((s) => s === 'reveal')).toHaveLength(1);
  expect(sheets).toContain('LINK');
  expectClean(problems);
});

test('if the reveal.js chunk cannot be fetched (twice), the page says so instead of staying blank', async ({
  page,
}) => {
  let asked = 0;
  await page.route(/reveal-runtime-[^/]*\.js$/, (r) => {
    asked++;
    return r.abort();
  });
  await page.goto('./#/title');
  await expect(page.getByRole('alert')).toHaveText(
    'The slides could not be loaded (a network error?). Reload the page to try again.',
  );
  expect(asked).toBeGreaterThanOrEqual(1);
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

test('an unknown or malformed hash shows the first slide and says so, never silently', async ({
  page,
  problems,
}) => {
  for (const [hash, asked] of [
    ['#/no-such-slide', 'no-such-slide'],
    ['#/%E0%A4%A', '%E0%A4%A'],
    ['#/../../etc', '../../etc'],
  ]) {
    await open(page, hash!);
    expect(await currentSlide(page)).toBe('title');
    // The first is a page load (the deck shows its first slide instead); the others change only
    // the hash of the open page (the slide on screen stays).
    await expect(page.locator('.unknown-slide')).toContainText(`No slide named '${asked}'.`);
  }
  await open(page, '#/title?keys=%%%&__proto__=1');
  expect(await currentSlide(page)).toBe('title');
  await expect(page.locator('.unknown-slide')).toHaveCount(0);
  expectClean(problems);
});

test('a mistyped id: a notice with the nearest id as a link, spoken once and not overwritten by "Slide 1 of 41"', async ({
  page,
  problems,
}) => {
  await open(page, '#/lagrange-wigle');
  const notice = page.locator('.unknown-slide');
  await expect(notice).toContainText(
    "No slide named 'lagrange-wigle'. Did you mean 'lagrange-wiggle'? Showing the first slide instead.",
  );
  await expect(notice).toBeInViewport();
  // It covers nothing: a band above the slide, which reveal scales into the rest of the window.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  expect(await noticeProblems(page, '.reveal .slides > section.present')).toEqual([]);
  // The live region holds the notice (with where the deck is), after the frame it was written in.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await expect(page.locator('#announcer')).toHaveText(
    /^No slide named 'lagrange-wigle'\. Did you mean 'lagrange-wiggle'\?.*Slide 1 of \d+/,
  );
  await notice.getByRole('link', { name: "'lagrange-wiggle'" }).click();
  await expect.poll(() => currentSlide(page)).toBe('lagrange-wiggle');
  await expect(page).toHaveURL(/#\/lagrange-wiggle$/);
  await expect(notice).toHaveCount(0);
  // An id typed into the address bar later: the notice again, the slide stays.
  await page.evaluate(() => (location.hash = '#/hermit'));
  await expect(notice).toContainText("No slide named 'hermit'. Did you mean 'hermite'?");
  expect(await currentSlide(page)).toBe('lagrange-wiggle');
  await notice.getByRole('button', { name: 'Dismiss this notice' }).click();
  await expect(notice).toHaveCount(0);
  // Dismissed, the band is gone and the slide has the whole window again.
  await expect.poll(async () => (await page.locator('.reveal').boundingBox())!.y).toBe(0);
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

test("clicker keys always turn the slide; a pointer drag leaves no focus on a handle; help lists exactly the deck's keys", async ({
  page,
  problems,
}) => {
  await open(page, '#/keyframing');
  // PageDown / PageUp from a focused slider and a focused handle (which use arrows) turn the slide.
  const slider = section(page, 'keyframing').locator('.demo-side input[type=range]').first();
  const value = await slider.inputValue();
  await slider.focus();
  await page.keyboard.press('PageDown');
  await expect.poll(() => currentSlide(page)).toBe('keys-as-points');
  await page.keyboard.press('PageUp');
  await expect.poll(() => currentSlide(page)).toBe('keyframing');
  expect(await section(page, 'keyframing').locator('.demo-side input[type=range]').first().inputValue()).toBe(
    value,
  );
  await section(page, 'keyframing').locator('.handle').first().focus();
  await page.keyboard.press('PageDown');
  await expect.poll(() => currentSlide(page)).toBe('keys-as-points');
  await page.keyboard.press('PageUp');
  await expect.poll(() => currentSlide(page)).toBe('keyframing');
  // A mouse drag of a handle: afterwards no handle has focus, and → turns the slide.
  const handle = section(page, 'keyframing').locator('.handle').first();
  const box = (await handle.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 30, box.y + box.height / 2 - 20, { steps: 4 });
  await page.mouse.up();
  expect(await page.evaluate(() => document.activeElement?.classList.contains('handle') ?? false)).toBe(
    false,
  );
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => currentSlide(page)).toBe('keys-as-points');
  await page.keyboard.press('ArrowLeft');
  await expect.poll(() => currentSlide(page)).toBe('keyframing');
  // H is not reveal's "navigate left" here; the help lists every key once, S among them, no H.
  await page.keyboard.press('h');
  await page.waitForTimeout(200);
  expect(await currentSlide(page)).toBe('keyframing');
  await page.keyboard.press('Shift+Slash'); // ? on a US keyboard
  const rows = page.locator('.r-overlay-help-content table.deck-help tbody tr');
  await expect(rows.first()).toBeVisible();
  const keys = (await rows.locator('td:first-child').allTextContents()).flatMap((k) => k.split(/\s+,\s+/));
  expect(new Set(keys).size).toBe(keys.length);
  expect(keys).toEqual(
    expect.arrayContaining(['S', 'K', 'J', 'L', 'D', 'Ctrl+Z', 'PageDown', 'PageUp', '?']),
  );
  expect(keys).not.toContain('H');
  await expect(page.locator('.r-overlay-help-content table')).toHaveCount(1);
  expectClean(problems);
});

test('embed mode shows one slide, without deck chrome, with a link to the full lecture', async ({
  page,
  problems,
}) => {
  await open(page, '#/keyframing', '?embed');
  await expect(page.locator('section[data-slide]')).toHaveCount(1);
  await expect(page.locator('.reveal .controls')).toBeHidden();
  const link = page.locator('a.open-full:not(.open-study)');
  await expect(link).toHaveText('open in the full lecture');
  expect(await link.getAttribute('href')).toMatch(/#\/keyframing$/);
  expect(await link.getAttribute('href')).not.toContain('embed');
  // Beside it, the same slide in the study view (the whole lecture as one page).
  const study = page.locator('a.open-study');
  await expect(study).toHaveText('read as one page');
  expect(await study.getAttribute('href')).toMatch(/\?view=study#\/keyframing$/);
  // Another query word after the mode word stays, and the link still names the page.
  await open(page, '#/hermite', '?embed&lang=en');
  expect(await link.getAttribute('href')).toBe(new URL('./?lang=en#/hermite', page.url()).href);
  // The deck's Copy link and Copy embed code keep the course's query word and put `embed` right.
  await page.context().grantPermissions(['clipboard-read', 'clipboard-write']);
  await open(page, '#/hermite', '?lang=en');
  const clip = (): Promise<string> => page.evaluate(() => navigator.clipboard.readText());
  await section(page, 'hermite').getByRole('button', { name: 'Copy link' }).click();
  await expect.poll(clip).toBe(new URL('./?lang=en#/hermite', page.url()).href);
  await section(page, 'hermite').getByRole('button', { name: 'Copy embed code' }).click();
  await expect.poll(clip).toContain(`src="${new URL('./?lang=en&amp;embed#/hermite', page.url()).href}"`);
  expect(await drawsInside(page, page.locator('.panel-view').first())).toBe(true);
  expectClean(problems);
});

test("reveal's help (?) links to the study view at the slide on screen", async ({ page, problems }) => {
  await open(page, '#/bezier');
  await page.keyboard.press('Shift+Slash');
  const link = page.locator('.r-overlay-help-content .help-study a');
  await expect(link).toBeVisible();
  expect(await link.getAttribute('href')).toMatch(/\?view=study#\/bezier$/);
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

test("on a portrait phone the slide is shown (not reveal's scroll view), panels stacked, and it draws", async ({
  page,
  problems,
}) => {
  await page.setViewportSize({ width: 390, height: 844 });
  await open(page, '#/keyframing');
  await expect(page.locator('html')).toHaveClass(/layout-reflow/);
  await expect(section(page, 'keyframing')).toHaveClass(/present/);
  expect(await currentSlide(page)).toBe('keyframing');
  expect(await drawsInside(page, section(page, 'keyframing').locator('.panel-view').first())).toBe(true);
  await page.keyboard.press('ArrowRight');
  await expect(page).toHaveURL(/#\/keys-as-points$/);
  expectClean(problems);
});
