import { readFileSync } from 'node:fs';
import { expect, expectClean, open, params, test } from './fixtures';

/**
 * Course pages deep-link to states of the deck: links saved from an earlier build must open the
 * same state in this one (the fixture was recorded by opening each link in that build).
 */
const saved = JSON.parse(readFileSync('tests/browser/permalinks-2026-12-15.json', 'utf8')) as {
  links: { link: string; slide: string; params: unknown }[];
};

test('permalinks saved from an earlier build open the same state', async ({ page, problems }) => {
  test.setTimeout(120_000);
  for (const { link, slide, params: expected } of saved.links) {
    await open(page, link);
    const got = await page.evaluate(() => (window as unknown as { __deck: { slide(): string } }).__deck.slide());
    expect(got, link).toBe(slide);
    expect(await params(page), link).toEqual(expected);
  }
  expectClean(problems);
});
