import { HERMITE, catmullRom, catmullRomSpline, catmullRomToHermite, type Point } from '../../math';
import { Arrow } from '../../scene/marks/arrow';
import { CurveLine } from '../../scene/marks/curve-line';
import { Formula, num as fmt } from '../../scene/formula/formula';
import { Polyline } from '../../scene/marks/polyline';
import { color, surface } from '../../scene/theme';
import { slider } from '../kit/controls';
import { el, para, split } from '../kit/layout';
import { entriesOf, entryFocus, light, taggedMatrix } from '../kit/matrix-entries';
import { partialMatrix, productSteps, stepEntry, sumTex } from '../kit/product-steps';
import { WorldLabel } from '../kit/world-label';
import { Dots } from '../../scene/marks/dots';
import { katexReady } from '../../scene/formula/formula';
import { pointHandles } from '../kit/point-handles';
import { equalUTicks } from '../kit/equal-u';
import { TANGENT_SCALE } from '../kit/tangent-rig';
import { copyAs, curveItems } from '../kit/copy-as';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import './style.css';
import txt from './demo-text';
import kitText from '../kit/text';

const BOUNDS = { x: [-2, 2], y: [-1.1, 1.1] } as const;
/** The lecture's typical tension, kept as a faint reference curve. */
const TYPICAL_S = 0.5;
/** The one segment from p2 to p3 that p1..p4 determine, with tension s. */
function crSegment(p: readonly Point[], s: number): ReturnType<typeof catmullRomSpline> {
  return catmullRomSpline([p[1]!, p[2]!], { tension: s, ends: { before: p[0]!, after: p[3]! } });
}
const G = taggedMatrix([['p_1'], ['p_2'], ['p_3'], ['p_4']], 'g');
/** The lecture's Catmull-Rom matrix in s, entries tagged so that pointing at one lights its p_j. */
const CR_S = [
  ['-s', '2-s', 's-2', 's'],
  ['2s', 's-3', '3-2s', '-s'],
  ['-s', '0', 's', '0'],
  ['0', '1', '0', '0'],
];

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const root = ctx.root;
  root.style.flexDirection = 'column';
  root.style.gap = '10px';
  // reflowed on a narrow column, the product breaks between H and T(s) and after the =
  const product = new Formula(root, '');
  product.el.style.fontSize = '26px';
  // the step-through of H × T(s): buttons, and the entry just built as its four products
  const steps = el('div', 'cr-steps', root);
  productSteps(steps, ctx, 'k', 'H × T(s)');
  const sum = new Formula(steps, '', false);
  sum.el.style.fontSize = '26px';
  const { main, side } = split(el('div', 'slide-body', root), 'wide');
  const panel = ctx.stage.panel(main, {
    bounds: BOUNDS,
    caption: txt.caption(kitText.tangentNote),
  });
  slider(side, ctx, 's', { label: txt.tension });
  const lecture = new Formula(
    side,
    // reflowed on a narrow column: P(u) = Uᵀ, then the matrix with its column of points
    `P(u) = \\nobreak U^T \\allowbreak ${taggedMatrix(CR_S, 'l')} ${G}`,
  );
  lecture.el.style.fontSize = '26px';
  para(side, txt.derivation);
  new Formula(
    side,
    `\\begin{gathered} P(0) = p_2,\\; P'(0) = s(p_3 - p_1) \\\\ P(1) = p_3,\\; P'(1) = s(p_4 - p_2) \\end{gathered}`,
  );

  const faint = surface().faint;
  const polygon = new Polyline({ capacity: 4, width: 3, color: faint });
  const reference = new CurveLine(100, { width: 3, color: color('catmullRom'), opacity: 0.4 });
  const curve = new CurveLine(100, { width: 5, color: color('catmullRom') });
  const arrows = [0, 1].map(() => new Arrow({ width: 4, color: color('hermite') }));
  panel.add(polygon, reference, curve, ...arrows);
  const ticks = equalUTicks(panel, ctx, 'ticks', { parent: side, maxSegments: 1 });

  let seg = crSegment(ctx.params.p, ctx.params.s);
  const drawArrows = (): void => {
    const p = ctx.params.p;
    const head = 16 / Math.max(1e-6, panel.pixelsPerUnit());
    [1, 2].forEach((k, j) =>
      arrows[j]!.set(
        p[k]!,
        p[k]!.map((x, d) => x + TANGENT_SCALE * seg.tangents[j]![d]!),
        head,
      ),
    );
    panel.invalidate();
  };
  panel.onLayout(drawArrows);

  // Pointing at entry (r, c) of the Catmull-Rom matrix (numbers or the lecture's) lights p_{c+1}, which it multiplies.
  const ring = new Dots({ capacity: 1, size: 46, ring: 5, color: color('object') });
  panel.add(ring);
  const ringLabel = new WorldLabel(panel, '', color('object'));
  let pointed: readonly [number, number] | null = null;
  const lightStep = (): void => {
    const k = ctx.params.k;
    const at = k < 16 ? stepEntry(k) : null;
    const lit: HTMLElement[] = [];
    if (at) {
      lit.push(...entriesOf(product.el, 'h', at[0], 'row'), ...entriesOf(product.el, 't', at[1], 'column'));
      lit.push(
        ...entriesOf(product.el, 'cr', at[0], 'row').filter(
          (e) => e.dataset.entry === `cr-${at[0]}-${at[1]}`,
        ),
      );
    }
    if (pointed) {
      const [r, c] = pointed;
      for (const root of [product.el, lecture.el])
        for (const tag of ['cr', 'l'])
          lit.push(...entriesOf(root, tag, r, 'row').filter((e) => e.dataset.entry === `${tag}-${r}-${c}`));
      lit.push(...entriesOf(lecture.el, 'g', c, 'row'));
    }
    light(
      product.el,
      lit.filter((e) => product.el.contains(e)),
    );
    light(
      lecture.el,
      lit.filter((e) => lecture.el.contains(e)),
    );
    ring.visible = pointed !== null;
    ringLabel.setVisible(pointed !== null);
    if (pointed) {
      const q = ctx.params.p[pointed[1]]!;
      ring.setPoints2([q]);
      ringLabel.set(
        [q[0]!, q[1]! - 0.3],
        `p${pointed[1] + 1} × (${CR_S[pointed[0]]![pointed[1]]!.replace('-', '−')})`,
      );
    }
    panel.invalidate();
  };
  const pointAt = (e: readonly [number, number] | null): void => {
    pointed = e;
    lightStep();
  };
  const off = [
    entryFocus(product.el, 'cr', (r, c) => txt.crEntry(r + 1, c + 1), pointAt),
    entryFocus(lecture.el, 'l', (r, c) => txt.lectureEntry(r + 1, c + 1, CR_S[r]![c]!), pointAt),
  ];

  const update = (): void => {
    const { s, p, k } = ctx.params;
    const t = catmullRomToHermite(s);
    const m = catmullRom(s);
    product.set(
      `\\underbrace{${taggedMatrix(HERMITE, 'h')}}_{\\displaystyle\\text{Hermite } H} \\allowbreak \\underbrace{${taggedMatrix(t, 't', 2)}}_{\\displaystyle T(s),\\ s\\,=\\,${fmt(s)}} = ` +
        `\\underbrace{${partialMatrix(m, k, 'cr', 2)}}_{\\displaystyle\\text{Catmull-Rom}}`,
    );
    sum.set(k < 16 ? sumTex(HERMITE, t, m, k, 'M', 2) : sumTex(HERMITE, t, m, 0, 'M', 2));
    lightStep();
    void katexReady().then(lightStep); // a first typesetting replaces the entries: light them again
    seg = crSegment(p, s);
    curve.setCurve(seg);
    ticks.set(seg);
    reference.setCurve(crSegment(p, TYPICAL_S));
    reference.visible = s !== TYPICAL_S;
    polygon.setPoints2(p);
    drawArrows();
    const [t0, t1] = seg.tangents;
    panel.describe(
      txt.describe(
        fmt(s),
        `(${fmt(t0![0]!)}, ${fmt(t0![1]!)})`,
        `(${fmt(t1![0]!)}, ${fmt(t1![1]!)})`,
        m[0].map((v) => fmt(v)),
      ),
    );
  };

  pointHandles(panel, ctx, 'p', {
    min: [BOUNDS.x[0], BOUNDS.y[0]],
    max: [BOUNDS.x[1], BOUNDS.y[1]],
    color: (i) => (i === 1 || i === 2 ? color('catmullRom') : color('key')),
  });
  // the one segment p2 → p3 with p1, p4 as its ends: as Bézier segments (three.js's CatmullRomCurve3
  // would draw p1 → p4 through all four)
  copyAs(side, () => curveItems(crSegment(ctx.params.p, ctx.params.s)));
  ctx.onParams(update);
  update();
  return { dispose: () => off.forEach((f) => f()) };
}
