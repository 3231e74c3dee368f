import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { expect, expectClean, open, params, section, test } from './fixtures';

/**
 * An exercise end to end (kit/exercise.ts), on the parabolic ease (decel-twice: D = 2A): a wrong
 * try says why and brings the hint, Show solution moves the knots to a passing state, and the
 * next check is right; by keyboard only; the attempts are in the permalink and, in the deck, in the
 * session's progress that the index slide shows.
 */
for (const mode of ['deck', 'embed'] as const) {
  test(`exercise, ${mode}: wrong try, hint, show solution, right`, async ({ page, problems }) => {
    await open(page, '#/parabolic-ease', mode === 'embed' ? '?embed' : '');
    const box = section(page, 'parabolic-ease').locator('.exercise[data-exercise="decel-twice"]');
    if (mode === 'deck') {
      await expect(box).not.toHaveAttribute('open', '');
      await box.locator('summary').focus();
      await page.keyboard.press('Enter');
    }
    await expect(box).toHaveAttribute('open', '');
    const verdict = box.locator('.exercise-verdict');
    const hint = box.locator('.exercise-hint');
    await expect(hint).toBeHidden();

    // A wrong try (the default has D = A), by keyboard.
    await box.getByRole('button', { name: 'Check' }).focus();
    await page.keyboard.press('Enter');
    await expect(verdict).toContainText('Not yet. A = 4.762, D = 4.762: D/A = 1.000, not 2');
    await expect(verdict).toHaveAttribute('data-correct', 'false');
    await expect(hint).toBeVisible();
    await expect(hint).toContainText('D/A = t1/(1 − t2)');
    expect(await params(page)).toMatchObject({ tries: 1 });
    await expect.poll(() => page.evaluate(() => location.hash), { timeout: 3000 }).toContain('tries=1');

    // Show solution: the state glides to t1 = 0.3, t2 = 0.85, and the verdict says why it passes.
    await box.getByRole('button', { name: 'Show solution' }).focus();
    await page.keyboard.press('Space');
    await expect(verdict).toContainText('Solution: A = 4.301, D = 8.602: D/A = 2.000');
    expect(await params(page)).toMatchObject({ t1: 0.3, t2: 0.85, tries: 1 });
    // t1 and t2 are the knots on v(t) (the slide has no sliders for them): handles with role slider.
    await expect(
      section(page, 'parabolic-ease').getByRole('slider', { name: 't2', exact: true }),
    ).toHaveAttribute('aria-valuenow', '0.850');

    // Checked again: right, the second attempt.
    await box.getByRole('button', { name: 'Check' }).click();
    await expect(verdict).toContainText('Right.');
    await expect(verdict).toHaveAttribute('data-correct', 'true');
    await expect(hint).toBeHidden();
    await expect(box.locator('.exercise-tries')).toHaveText('Checked 2 times.');

    // A change of the state hides the verdict that judged the old one.
    await section(page, 'parabolic-ease').getByRole('slider', { name: 't1', exact: true }).focus();
    await page.keyboard.press('ArrowLeft');
    await expect(verdict).toBeHidden();

    if (mode === 'deck') {
      const stored = await page.evaluate(() => sessionStorage.getItem('keyframing:exercises'));
      expect(JSON.parse(stored!)).toMatchObject({
        'decel-twice': { attempts: 2, correct: true, shown: true },
      });
      await page.evaluate(() =>
        (window as unknown as { __deck: { goTo(id: string): Promise<void> } }).__deck.goTo('exercises'),
      );
      const item = section(page, 'exercises').locator('li[data-exercise="decel-twice"]');
      await expect(item).toContainText('solved (2 tries)');
      await expect(section(page, 'exercises').locator('.exercises-summary')).toHaveText(
        '1 of 13 exercises solved in this session.',
      );
      await expect(item.locator('a')).toHaveAttribute('href', /#\/parabolic-ease$/);
    }
    expectClean(problems);
  });
}

// Results to a course page on another origin: only with ?report=<that origin>, only to it.
let server: Server;
let frames = '';
test.beforeAll(async () => {
  server = createServer((req, res) => {
    res.setHeader('Content-Type', 'text/html');
    res.end(`<!doctype html><title>Week 5</title>
<script>
window.received = [];
addEventListener('message', (e) => {
  const from = [...document.querySelectorAll('iframe')].find((f) => f.contentWindow === e.source);
  window.received.push({ frame: from ? from.id : '?', origin: e.origin, data: e.data });
});
</script>${frames}`);
  });
  await new Promise<void>((r) => server.listen(0, 'localhost', r));
});
test.afterAll(() => server.close());

test('embed with report=<origin> posts each checked attempt to exactly that parent origin; nothing otherwise', async ({
  page,
  baseURL,
}) => {
  const host = `http://localhost:${(server.address() as AddressInfo).port}`;
  const src = (q: string): string => `${baseURL}?embed${q}#/parabolic-ease`;
  frames = [
    ['right', `&report=${encodeURIComponent(host)}`],
    ['other', '&report=https://elsewhere.example'],
    ['none', ''],
  ]
    .map(
      ([id, q]) =>
        `<iframe id="${id}" src="${src(q!)}" sandbox="allow-scripts" width="960" height="540" title="${id}"></iframe>`,
    )
    .join('\n');
  await page.goto(`${host}/week5.html`);
  for (const id of ['right', 'other', 'none']) {
    const f = page.frameLocator(`#${id}`);
    await expect(f.locator('html')).toHaveAttribute('data-ready', '1', { timeout: 30_000 });
    await f.locator('.exercise').getByRole('button', { name: 'Check' }).click();
    await expect(f.locator('.exercise-verdict')).toContainText('Not yet.');
  }
  const right = page.frameLocator('#right');
  await right.locator('.exercise').getByRole('button', { name: 'Show solution' }).click();
  await expect(right.locator('.exercise-verdict')).toContainText('Solution:');
  await right.locator('.exercise').getByRole('button', { name: 'Check' }).click();
  await expect(right.locator('.exercise-verdict')).toContainText('Right.');
  // the frame is sandboxed without allow-same-origin: its origin is opaque ('null')
  await expect
    .poll(() => page.evaluate(() => (window as unknown as { received: unknown[] }).received))
    .toEqual([
      {
        frame: 'right',
        origin: 'null',
        data: { type: 'keyframing:result', exercise: 'decel-twice', correct: false, attempts: 1 },
      },
      {
        frame: 'right',
        origin: 'null',
        data: { type: 'keyframing:result', exercise: 'decel-twice', correct: true, attempts: 2 },
      },
    ]);
});
