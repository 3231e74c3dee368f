import { HERMITE, hermiteSpline, powerBasis } from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import { Formula, bmatrix, num } from '../../scene/formula/formula';
import { color } from '../../scene/theme';
import { choices, slider } from '../kit/controls';
import { split } from '../kit/layout';
import { entriesOf, entryFocus, light, taggedMatrix } from '../kit/matrix-entries';
import { WorldLabel } from '../kit/world-label';
import { equalUTicks } from '../kit/equal-u';
import { tangentRig, tipOf } from '../kit/tangent-rig';
import { copyAs, curveItems } from '../kit/copy-as';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import '../hermite/style.css';
import txt from './demo-text';
import kitText from '../kit/text';

const B = { x: [-2.6, 2.6] as const, y: [-1.8, 1.8] as const };

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root, 'wide');
  const panel = ctx.stage.panel(main, {
    bounds: B,
    caption: txt.caption(kitText.tangentNote),
  });
  const whole = new CurveLine(300, { width: 4, color: color('hermite'), opacity: 0.35 });
  const part = new CurveLine(150, { width: 6, color: color('hermite') });
  const dot = new Dots({ capacity: 1, size: 20, color: color('object') });
  panel.add(whole, part, dot);
  tangentRig(panel, ctx, {
    points: 'p',
    tangents: 't',
    bounds: B,
    pointLabels: ['p1', 'p2', 'p3'],
    tangentLabels: ['p′1', 'p′2', 'p′3'],
  });

  new Formula(
    side,
    "P(u) = U^T M B, \\quad B = \\begin{bmatrix} p_i \\\\ p_{i+1} \\\\ p'_i \\\\ p'_{i+1} \\end{bmatrix}",
  );
  choices(side, ctx, 'seg', txt.segment, txt.segments);
  slider(side, ctx, 'u', { label: txt.parameter });
  const uRow = new Formula(side, '', true, 'hermite-eqs');
  const mb = new Formula(side, '', true, 'hermite-eqs');
  const result = new Formula(side, '', true, 'hermite-eqs');
  const ticks = equalUTicks(panel, ctx, 'ticks', { parent: side, maxSegments: 2 });

  const update = (): void => {
    const { p, t, seg, u } = ctx.params;
    const curve = hermiteSpline(p, t);
    whole.setCurve(curve);
    ticks.set(curve);
    const i = Number(seg) - 1;
    const n = curve.segments;
    part.setCurveRange(curve, i / n, (i + 1) / n);
    // B of segment i as the math layer stores it: [p_i, p_{i+1}, p′_i, p′_{i+1}] (local u).
    const G = curve.hermiteGeometry(i);
    const P = curve.at((i + u) / n);
    dot.setPoints([P[0]!, P[1]!, 0]);
    uRow.set(`U^T = ${bmatrix([powerBasis(u)])}`);
    const k = i + 1;
    const names = [`p_${k}`, `p_${k + 1}`, `p'_${k}`, `p'_${k + 1}`];
    // reflowed on a narrow column the product wraps between M and B (each stays with its name)
    mb.set(
      `M = \\nobreak ${taggedMatrix(HERMITE, 'm')} \\quad \\allowbreak B = \\nobreak ${taggedMatrix(
        G.map((g) => [g[0]!, g[1]!]),
        'b',
        2,
      )}\\begin{matrix}${names.join('\\\\')}\\end{matrix}`,
    );
    result.set(`P(${num(u)}) = U^T M B = (${num(P[0]!)},\\ ${num(P[1]!)})`);
    panel.describe(txt.describe(k, u, num(P[0]!), num(P[1]!)));
    showLit();
    panel.invalidate();
  };

  // Pointing at M's entry (r, c) lights B's row c, the geometric term it multiplies, here and in the picture.
  const ring = new Dots({ capacity: 1, size: 46, ring: 5, color: color('object') });
  panel.add(ring);
  const ringLabel = new WorldLabel(panel, '', color('object'));
  let lit: { tag: 'm' | 'b'; r: number; c: number } | null = null;
  const TERMS = ['p_i', 'p_{i+1}', "p'_i", "p'_{i+1}"];
  const termName = (c: number): string => {
    const k = Number(ctx.params.seg);
    return [`p${k}`, `p${k + 1}`, `p′${k}`, `p′${k + 1}`][c]!;
  };
  const showLit = (): void => {
    ring.visible = lit !== null;
    ringLabel.setVisible(lit !== null);
    if (!lit) return light(mb.el, []);
    const row = lit.tag === 'm' ? lit.c : lit.r;
    const own = entriesOf(mb.el, lit.tag, lit.r, 'row').filter(
      (e) => lit!.tag === 'b' || e.dataset.entry === `m-${lit!.r}-${lit!.c}`,
    );
    light(mb.el, [...own, ...entriesOf(mb.el, 'b', row, 'row')]);
    const i = Number(ctx.params.seg) - 1;
    const { p, t } = ctx.params;
    const at = row < 2 ? p[i + row]! : tipOf(p[i + row - 2]!, t[i + row - 2]!);
    ring.setPoints2([at]);
    // under the ring, clear of the handle's own tag: which term, and the weight this entry gives it
    const weight = lit.tag === 'm' ? txt.rowOfM(String(HERMITE[lit.r]![lit.c]), lit.r + 1) : '';
    ringLabel.set([at[0]!, at[1]! - 0.32], `${termName(row)}${weight}`);
    panel.invalidate();
  };
  const off = [
    entryFocus(
      mb.el,
      'm',
      (r, c) => txt.mEntry(r + 1, c + 1, String(HERMITE[r]![c]), TERMS[c]!),
      (e) => {
        lit = e ? { tag: 'm', r: e[0], c: e[1] } : null;
        showLit();
      },
    ),
    entryFocus(
      mb.el,
      'b',
      (r, c) => txt.bEntry(r + 1, TERMS[r]!, c ? 'y' : 'x'),
      (e) => {
        lit = e ? { tag: 'b', r: e[0], c: e[1] } : null;
        showLit();
      },
    ),
  ];
  copyAs(side, () => curveItems(hermiteSpline(ctx.params.p, ctx.params.t)));
  ctx.onParams(update);
  update();
  return { dispose: () => off.forEach((f) => f()) };
}
