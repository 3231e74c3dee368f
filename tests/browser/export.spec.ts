import {
  arcLength,
  catmullRomSpline,
  constantSpeed,
  cssLinear,
  cubicBezierFit,
  monotoneSpeedCurve,
  parabolicEase,
  preciseArcLengthTable,
  sineEase,
  sineLinearEase,
  svgPathData,
  bezierSpline,
  hermiteSpline,
  linearSpline,
  naturalSpline,
  threeBezierCode,
  threeCatmullRomCode,
  uAtArcLength,
  type PiecewiseCubic,
  type SpeedProfile,
} from '../../src/math';
import { expect, expectClean, open, section, test } from './fixtures';

/**
 * The exports against the browser's own engines: an element animated through the Web Animations API
 * with the exported easing, its progress sampled at 101 times against distance(t); SVG's
 * getTotalLength / getPointAtLength on the exported path against our arcLength and curve.
 */
const PROFILES: [string, SpeedProfile][] = [
  ['constant', constantSpeed],
  ['sine', sineEase],
  ['sine + linear', sineLinearEase(0.25, 0.7)],
  ['parabolic', parabolicEase(0.3, 0.7)],
  [
    'designer',
    monotoneSpeedCurve([
      [0.3, 0.08],
      [0.55, 0.55],
      [0.8, 0.85],
    ]),
  ],
];

test('CSS easings: Web Animations progress at 101 times against distance(t)', async ({ page }) => {
  await page.setContent('<div id="x" style="width:10px;height:10px"></div>');
  const sample = (easing: string): Promise<number[]> =>
    page.evaluate((easing) => {
      const a = document
        .getElementById('x')!
        .animate([{ opacity: 0 }, { opacity: 1 }], { duration: 1000, easing, fill: 'both' });
      a.pause();
      return Array.from({ length: 101 }, (_, i) => {
        a.currentTime = i * 10;
        return a.effect!.getComputedTiming().progress as number;
      });
    }, easing);
  for (const [name, p] of PROFILES) {
    const lin = cssLinear(p);
    const got = await sample(lin.css);
    const err = Math.max(...got.map((v, i) => Math.abs(v - p.distance(i / 100))));
    expect(err, `${name} linear(): ${lin.css.slice(0, 60)}…`).toBeLessThanOrEqual(1e-3);
    const fit = cubicBezierFit(p);
    const gotB = await sample(fit.css);
    const errB = Math.max(...gotB.map((v, i) => Math.abs(v - p.distance(i / 100))));
    // the browser solves cubic-bezier() to its own precision (~1e-6): the stated error holds
    expect(errB, `${name} ${fit.css}`).toBeLessThanOrEqual(fit.maxError + 1e-4);
  }
});

/** The path scaled ×100 (an exact linear map): Skia measures paths to about half a unit. */
const SCALE = 100;
const scaled = (pts: number[][]): number[][] => pts.map((p) => p.map((x) => x * SCALE));
const keys = [
  [-1.9, -0.5],
  [-1.2, 0.6],
  [-0.4, -0.3],
  [0.4, 0.7],
  [1.2, -0.4],
];
const CURVES: [string, PiecewiseCubic, PiecewiseCubic][] = [
  ['Catmull-Rom', catmullRomSpline(keys, { tension: 0.5 }), catmullRomSpline(scaled(keys), { tension: 0.5 })],
  [
    'Hermite',
    hermiteSpline(
      [
        [-1.6, -0.7],
        [1.6, 0.6],
      ],
      [
        [1.5, 3.6],
        [2.1, -2.7],
      ],
    ),
    hermiteSpline(
      scaled([
        [-1.6, -0.7],
        [1.6, 0.6],
      ]),
      scaled([
        [1.5, 3.6],
        [2.1, -2.7],
      ]),
    ),
  ],
  [
    'Bézier',
    bezierSpline([
      [-1.5, -0.7],
      [-0.9, 0.8],
      [0.7, 0.9],
      [1.5, -0.5],
    ]),
    bezierSpline(
      scaled([
        [-1.5, -0.7],
        [-0.9, 0.8],
        [0.7, 0.9],
        [1.5, -0.5],
      ]),
    ),
  ],
  ['linear', linearSpline(keys), linearSpline(scaled(keys))],
  ['natural', naturalSpline(keys), naturalSpline(scaled(keys))],
];

test('SVG path d: getTotalLength and getPointAtLength against arcLength and the curve', async ({ page }) => {
  await page.setContent(
    '<svg xmlns="http://www.w3.org/2000/svg" width="800" height="400"><path id="p" fill="none" stroke="black"/></svg>',
  );
  for (const [name, curve, big] of CURVES) {
    const d = svgPathData(big, { digits: 9 });
    const L = arcLength(curve);
    const table = preciseArcLengthTable(curve, 400);
    const ss = Array.from({ length: 21 }, (_, i) => (i / 20) * L);
    const got = await page.evaluate(
      ({ d, ss, scale }) => {
        const p = document.getElementById('p') as unknown as SVGPathElement;
        p.setAttribute('d', d);
        return {
          total: p.getTotalLength() / scale,
          at: ss.map((s) => {
            const q = p.getPointAtLength(s * scale);
            return [q.x / scale, -q.y / scale];
          }),
        };
      },
      { d, ss, scale: SCALE },
    );
    expect(Math.abs(got.total - L) / L, `${name}: length ${got.total} vs ${L}`).toBeLessThan(1e-4);
    const worst = Math.max(
      ...ss.map((s, i) => {
        const q = curve.at(uAtArcLength(table, s, 'cubic'));
        return Math.hypot(got.at[i]![0]! - q[0]!, got.at[i]![1]! - q[1]!);
      }),
    );
    expect(worst, `${name}: point at length`).toBeLessThan(1e-3 * L);
  }
});

test('Copy as … on a slide: the menu lists the formats and copies the CSS easing', async ({
  page,
  context,
  problems,
}) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await open(page, '#/parabolic-ease');
  const menu = section(page, 'parabolic-ease').locator('.copy-as');
  await menu.locator('summary').click();
  const item = menu.getByRole('button', { name: /CSS linear\(\) easing/ });
  await expect(item).toContainText(/stops, distance error ≤ /);
  await expect(menu.getByRole('button', { name: /cubic-bezier\(\)/ })).toContainText(
    /largest distance error 0\.\d{3}/,
  );
  await item.click();
  await expect(menu.locator('.copy-as-status')).toHaveText('Copied: CSS linear() easing.');
  const text = await page.evaluate(() => navigator.clipboard.readText());
  expect(text).toBe(cssLinear(parabolicEase(0.3, 0.7)).css);
  // The same page, two more slides: ease-in-out copies the sine ease; sine-vs-parabolic both eases, named.
  const copied = async (id: string, name: RegExp): Promise<string> => {
    await page.evaluate(
      (id) => (window as unknown as { __deck: { goTo(id: string): void } }).__deck.goTo(id),
      id,
    );
    const m = section(page, id).locator('.copy-as');
    await m.locator('summary').click();
    await m.getByRole('button', { name }).click();
    await expect(m.locator('.copy-as-status')).toHaveText(/^Copied: /);
    return page.evaluate(() => navigator.clipboard.readText());
  };
  expect(await copied('ease-in-out', /CSS linear\(\) easing/)).toBe(cssLinear(sineEase).css);
  expect(await copied('sine-vs-parabolic', /CSS linear\(\) easing, parabolic/)).toBe(
    cssLinear(parabolicEase(0.3, 0.7)).css,
  );
  const svp = section(page, 'sine-vs-parabolic').locator('.copy-as');
  await svp.getByRole('button', { name: /cubic-bezier\(\), sine/ }).click();
  await expect(svp.locator('.copy-as-status')).toHaveText('Copied: CSS cubic-bezier(), sine.');
  expect(await page.evaluate(() => navigator.clipboard.readText())).toBe(cubicBezierFit(sineEase).css);
  expectClean(problems);
});

/** The slides of issue 16 that copy their curves, and what each copies from its own state. */
type P = Record<string, unknown> & {
  p: number[][];
  pts: number[][];
  keys: number[][];
  t: number[][];
  s: number;
  scheme: string;
};
const crSegment = (v: P): PiecewiseCubic =>
  catmullRomSpline([v.p[1]!, v.p[2]!], { tension: v.s, ends: { before: v.p[0]!, after: v.p[3]! } });
const COPIES: [string, string, (v: P) => string][] = [
  ['linear-spline', 'SVG path d', (v) => svgPathData(linearSpline(v.pts))],
  ['composite-segments', 'SVG path d', (v) => svgPathData(catmullRomSpline(v.pts))],
  ['curves-summary', 'natural spline: SVG path d', (v) => svgPathData(naturalSpline(v.p))],
  ['hermite-matrix', 'three.js: CurvePath', (v) => threeBezierCode(hermiteSpline(v.p, v.t))],
  ['catmull-rom-matrix', 'SVG path d', (v) => svgPathData(crSegment(v))],
  ['space-curve', 'three.js: CatmullRomCurve3', (v) => threeCatmullRomCode(v.keys, 0.5)],
];

test('Copy as … on the curve slides: each copies its own curve; a 3-D curve offers no SVG', async ({
  page,
  context,
  problems,
}) => {
  test.setTimeout(90_000);
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await open(page, `#/${COPIES[0]![0]}`);
  for (const [id, label, expected] of COPIES) {
    await page.evaluate(
      (x) => (window as unknown as { __deck: { goTo(id: string): Promise<void> } }).__deck.goTo(x),
      id,
    );
    const menu = section(page, id).locator('.copy-as');
    await menu.locator('summary').click();
    const item = menu.getByRole('button', { name: label });
    await item.first().click();
    await expect(menu.locator('.copy-as-status')).toContainText('Copied: ');
    const v = (await page.evaluate(() =>
      (window as unknown as { __deck: { params(): unknown } }).__deck.params(),
    )) as P;
    expect(await page.evaluate(() => navigator.clipboard.readText()), id).toBe(expected(v));
    if (id === 'space-curve') await expect(menu.getByRole('button', { name: /SVG/ })).toHaveCount(0);
    if (id === 'curves-summary') {
      // one pair per cubic scheme shown; Lagrange (degree 6) is not offered as cubic Béziers
      await expect(menu.getByRole('button', { name: /Lagrange/ })).toHaveCount(0);
      await expect(menu.getByRole('button', { name: /^natural spline: / })).toHaveCount(2);
    }
  }
  expectClean(problems);
});
