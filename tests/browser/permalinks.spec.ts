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
    const got = await page.evaluate(() =>
      (window as unknown as { __deck: { slide(): string } }).__deck.slide(),
    );
    expect(got, link).toBe(slide);
    // Every field saved then is the same now; a field added since is at its default.
    const now = (await params(page)) as Record<string, unknown>;
    const spec = (await page.evaluate(() =>
      (window as unknown as { __deck: { spec(): unknown } }).__deck.spec(),
    )) as Record<string, { default: unknown }>;
    // A number field that became a choice of the same values (hermite-matrix's seg: 1 | 2 → '1' | '2')
    // reads the old link's number as its text.
    const old = Object.fromEntries(
      Object.entries(expected as Record<string, unknown>).map(([k, v]) => [
        k,
        typeof v === 'number' && typeof now[k] === 'string' ? String(v) : v,
      ]),
    );
    const added = Object.fromEntries(
      Object.keys(now)
        .filter((k) => !(k in old))
        .map((k) => [k, spec[k]!.default]),
    );
    expect(now, link).toEqual({ ...old, ...added });
  }
  expectClean(problems);
});
