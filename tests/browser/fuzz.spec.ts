import fc from 'fast-check';
import { drawsInside, expect, open, section, slideIds, test } from './fixtures';

type Field =
  | { kind: 'number' | 'int'; min: number; max: number }
  | { kind: 'bool' }
  | { kind: 'enum'; options: string[] }
  | { kind: 'points'; dimension: number; minLength: number; maxLength: number; min: number; max: number };

const CASES = Number(process.env.FUZZ_CASES ?? 1000);

/** Values for one field: mostly plausible, some out of range, some garbage. */
function fieldValue(f: Field): fc.Arbitrary<string> {
  const junk = fc.constantFrom('', 'NaN', '1e309', '-1e309', 'Infinity', '%E0%A4%A', '__proto__', '0x10', ' 1', '1;2', ',,,', '%00');
  const num = fc.double({ min: -1e6, max: 1e6, noNaN: true }).map(String);
  const near = (lo: number, hi: number): fc.Arbitrary<string> =>
    fc.double({ min: lo - (hi - lo), max: hi + (hi - lo), noNaN: true }).map((v) => String(Number(v.toFixed(4))));
  switch (f.kind) {
    case 'number':
    case 'int':
      return fc.oneof({ weight: 6, arbitrary: near(f.min, f.max) }, { weight: 1, arbitrary: num }, { weight: 1, arbitrary: junk });
    case 'bool':
      return fc.oneof(fc.constantFrom('0', '1', 'true', 'false'), junk);
    case 'enum':
      return fc.oneof({ weight: 4, arbitrary: fc.constantFrom(...f.options) }, { weight: 1, arbitrary: junk });
    case 'points': {
      const coord = fc.oneof({ weight: 8, arbitrary: near(f.min, f.max) }, { weight: 1, arbitrary: junk });
      const point = fc.array(coord, { minLength: f.dimension, maxLength: f.dimension }).map((c) => c.join(','));
      // Coincident points are ordinary input: repeat one point sometimes.
      const list = fc.array(point, { minLength: Math.max(0, f.minLength - 1), maxLength: f.maxLength + 1 });
      const same = point.map((p) => Array.from({ length: f.minLength }, () => p));
      return fc.oneof({ weight: 5, arbitrary: list }, { weight: 1, arbitrary: same }).map((ps) => ps.join(';'));
    }
  }
}

function queries(spec: Record<string, Field>, seed: number): string[] {
  const keys = Object.keys(spec);
  const q = fc.tuple(...keys.map((k) => fc.option(fieldValue(spec[k]!), { nil: undefined, freq: 3 }))).map((vals) =>
    keys.flatMap((k, i) => (vals[i] === undefined ? [] : [`${k}=${encodeURIComponent(vals[i]!)}`])).join('&'),
  );
  return fc.sample(q, { seed, numRuns: CASES });
}

for (const [n, id] of slideIds().entries()) {
  test(`fuzz ${id}: ${CASES} seeded permalinks always draw and never show NaN; context loss and restore`, async ({ page, problems }) => {
    test.setTimeout(180_000);
    await open(page, `#/${id}`);
    const spec = (await page.evaluate(() => (window as unknown as { __deck: { spec(): unknown } }).__deck.spec())) as Record<string, Field>;
    const cases = queries(spec, 20261214 + n);
    const bad = await page.evaluate(
      ({ id, cases }) => {
        const found: string[] = [];
        const sel = `section[data-slide="${id}"]`;
        cases.forEach((q, i) => {
          history.replaceState(null, '', `#/${id}?${q}`);
          window.dispatchEvent(new PopStateEvent('popstate'));
          if (i % 50 === 0 || i === cases.length - 1) {
            const s = document.querySelector<HTMLElement>(sel)!;
            if (/\bNaN\b|undefined|Infinity/.test(s.innerText) || /NaN/.test(s.innerHTML.replace(/\s+/g, ''))) found.push(q);
            if (s.querySelector('.mount-error')) found.push(`mount error: ${q}`);
          }
        });
        return found;
      },
      { id, cases },
    );
    expect(bad, 'queries whose slide showed NaN').toEqual([]);
    const s = section(page, id);
    expect(await drawsInside(page, s.locator('.panel-view').first()), 'still draws after fuzzing').toBe(true);

    await page.evaluate(() => {
      const gl = document.querySelector<HTMLCanvasElement>('.gl-canvas')!.getContext('webgl2')!;
      const ext = gl.getExtension('WEBGL_lose_context')!;
      (window as unknown as { __lose: WEBGL_lose_context }).__lose = ext;
      ext.loseContext();
    });
    await page.waitForTimeout(200);
    await page.evaluate(() => (window as unknown as { __lose: WEBGL_lose_context }).__lose.restoreContext());
    await page.waitForTimeout(600);
    await page.evaluate(() => window.dispatchEvent(new Event('resize')));
    expect(await drawsInside(page, s.locator('.panel-view').first()), 'draws again after a context restore').toBe(true);
    expect(problems.page).toEqual([]);
    expect(problems.console.filter((m) => !/CONTEXT_LOST|context lost/i.test(m))).toEqual([]);
  });
}
