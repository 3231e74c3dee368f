import { hermiteSpline } from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Formula, num } from '../../scene/formula/formula';
import { color } from '../../scene/theme';
import { choices } from '../kit/controls';
import { para, split } from '../kit/layout';
import { equalUTicks } from '../kit/equal-u';
import { tangentRig } from '../kit/tangent-rig';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import { hermiteThrough } from './exercise';
import { exercise } from '../kit/exercise/panel';
import { copyAs, curveItems } from '../kit/copy-as';
import './style.css';
import txt from './demo-text';
import kitText from '../kit/text';

const B = { x: [-2.4, 2.4] as const, y: [-2, 2] as const };

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root, 'wide');
  const panel = ctx.stage.panel(main, {
    bounds: B,
    caption: txt.caption(kitText.tangentNote),
  });
  const curveLine = new CurveLine(200, { width: 5, color: color('hermite') });
  panel.add(curveLine);
  tangentRig(panel, ctx, {
    points: 'p',
    tangents: 't',
    bounds: B,
    pointLabels: ['p1 = P(0)', 'p2 = P(1)'],
    tangentLabels: ['P′(0)', 'P′(1)'],
  });

  // the lecture's cubic and its derivative, per coordinate, before the four conditions that fix it
  new Formula(
    side,
    "\\begin{aligned}P_x(u) &= a_x u^3 + b_x u^2 + c_x u + d_x\\\\ P'_x(u) &= 3a_x u^2 + 2b_x u + c_x\\end{aligned}",
    true,
    'hermite-cubic',
  );
  choices(side, ctx, 'component', txt.component, { x: 'x', y: 'y' });
  const given = new Formula(side, '', true, 'hermite-eqs');
  para(side, txt.solution, 'hermite-solution-label');
  const solved = new Formula(side, '', true, 'hermite-eqs formula-wide');
  // a narrow column: a and b break after their first term, the value on the second line
  const solvedNarrow = new Formula(side, '', true, 'hermite-eqs formula-narrow');
  const ticks = equalUTicks(panel, ctx, 'ticks', { parent: side, maxSegments: 1 });

  const update = (): void => {
    const { p, t, component } = ctx.params;
    const curve = hermiteSpline(p, t);
    curveLine.setCurve(curve);
    ticks.set(curve);
    const d = component === 'x' ? 0 : 1;
    // [P(0), P(1), P′(0), P′(1)] and [a, b, c, d] of the single segment, from the math layer.
    const [g0, g1, g2, g3] = curve.hermiteGeometry(0).map((v) => v[d]!);
    const co = curve.coefficients;
    const [a, b, c, dd] = [0, 1, 2, 3].map((k) => co[k * 2 + d]!);
    const s = `_${component}`;
    given.set(
      `\\begin{aligned}P${s}(0) &= d${s} &&= ${num(g0!)}\\\\ P${s}(1) &= a${s} + b${s} + c${s} + d${s} &&= ${num(g1!)}\\\\ P'${s}(0) &= c${s} &&= ${num(g2!)}\\\\ P'${s}(1) &= 3a${s} + 2b${s} + c${s} &&= ${num(g3!)}\\end{aligned}`,
    );
    solved.set(
      `\\begin{aligned}a${s} &= 2(P${s}(0) - P${s}(1)) + P'${s}(0) + P'${s}(1) = ${num(a!)}\\\\ b${s} &= 3(P${s}(1) - P${s}(0)) - 2P'${s}(0) - P'${s}(1) = ${num(b!)}\\\\ c${s} &= P'${s}(0) = ${num(c!)}\\\\ d${s} &= P${s}(0) = ${num(dd!)}\\end{aligned}`,
    );
    solvedNarrow.set(
      `\\begin{aligned}a${s} &= 2(P${s}(0) - P${s}(1))\\\\ &\\quad + P'${s}(0) + P'${s}(1) = ${num(a!)}\\\\ b${s} &= 3(P${s}(1) - P${s}(0))\\\\ &\\quad - 2P'${s}(0) - P'${s}(1) = ${num(b!)}\\\\ c${s} &= P'${s}(0) = ${num(c!)}\\\\ d${s} &= P${s}(0) = ${num(dd!)}\\end{aligned}`,
    );
    const f = (v: readonly number[]): string => `(${v.map((x) => x.toFixed(2)).join(', ')})`;
    panel.describe(txt.describe(f(p[0]!), f(p[1]!), f(t[0]!), f(t[1]!)));
  };
  exercise(side, ctx, hermiteThrough, { panel });
  copyAs(side, () => curveItems(hermiteSpline(ctx.params.p, ctx.params.t)));
  ctx.onParams(update);
  update();
}
