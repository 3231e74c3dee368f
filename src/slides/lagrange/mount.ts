import { lagrangeCoefficients } from '../../math';
import { Dots } from '../../scene/marks/dots';
import { Formula, bmatrix, num } from '../../scene/formula/formula';
import { Plot } from '../../scene/plot/plot';
import { color } from '../../scene/theme';
import { bullets, para, split } from '../kit/layout';
import { pointHandles } from '../kit/point-handles';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import { lagrangeLine } from './exercise';
import { exercise } from '../kit/exercise/panel';
import txt from './demo-text';

const U: readonly [number, number] = [0, 4];
const X: readonly [number, number] = [-2, 3];
/** Knots closer than this in u make the system nearly singular: a drag stops there. */
const MIN_GAP = 0.1;
/**
 * Keep the three knots ordered and at least `gap` apart inside [lo, hi] (a drag, or a permalink
 * with u1 = u2): the 3×3 system then always has one solution.
 */
function distinctKnots(us: readonly number[], gap = MIN_GAP, lo = U[0], hi = U[1]): number[] {
  const n = us.length;
  const out = us.map((u) => Math.min(hi, Math.max(lo, u)));
  for (let i = 0; i < n; i++)
    out[i] = Math.min(hi - (n - 1 - i) * gap, Math.max(out[i]!, i > 0 ? out[i - 1]! + gap : lo));
  for (let i = n - 2; i >= 0; i--) out[i] = Math.min(out[i]!, out[i + 1]! - gap);
  return out;
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root, 'wide');
  const plot = new Plot(ctx.stage, main, {
    x: U,
    y: X,
    xLabel: 'u',
    yLabel: 'x',
    caption: 'x(u) = au² + bu + c',
    legend: false,
  });
  const dots = new Dots({ capacity: 3, size: 12, color: color('key') });
  plot.panel.add(dots);
  let coef = [0, 0, 0];
  plot.fn('x(u)', color('lagrange'), (u) => coef[0]! * u * u + coef[1]! * u + coef[2]!, 200, 5);

  bullets(side, [...txt.bullets]);
  new Formula(side, 'x_i = a u_i^2 + b u_i + c, \\quad i = 1, 2, 3');
  const system = new Formula(side, '');
  const solution = new Formula(side, '');
  const note = para(side, '', 'lagrange-note');

  /** The state with its knots made distinct: what is drawn and solved. */
  const safe = (pts: readonly number[][]): number[][] => {
    const us = distinctKnots(pts.map((p) => p[0]!));
    return pts.map((p, i) => [us[i]!, Math.min(X[1], Math.max(X[0], p[1]!))]);
  };

  const update = (): void => {
    const pts = safe(ctx.params.pts);
    const us = pts.map((p) => p[0]!);
    const { coefficients, matrix } = lagrangeCoefficients(
      us,
      pts.map((p) => [p[1]!]),
    );
    coef = coefficients[0]!;
    plot.setFn('x(u)', (u) => coef[0]! * u * u + coef[1]! * u + coef[2]!);
    dots.setPoints2(pts);
    const rows = matrix.map((r) => r.map((v) => num(v)));
    system.set(
      `${bmatrix(rows)}\\begin{bmatrix}a\\\\b\\\\c\\end{bmatrix} = ${bmatrix(pts.map((p) => [p[1]!]))}`,
    );
    const [a, b, c] = coef.map((v) => num(v));
    solution.set(`a = ${a},\\quad b = ${b},\\quad c = ${c}`);
    const touching = us.findIndex((u, i) => i > 0 && u - us[i - 1]! <= MIN_GAP + 1e-9);
    note.textContent = touching > 0 ? txt.knotsApart(touching, MIN_GAP) : txt.eachRow;
    plot.panel.describe(txt.describe(a!, b!, c!, pts));
  };

  pointHandles(plot.panel, ctx, 'pts', {
    label: (i) => `(u${i + 1}, x${i + 1})`,
    at: (p, i) => safe(p.pts)[i]!,
    min: [U[0], X[0]],
    max: [U[1], X[1]],
    color: color('key'),
    step: 0.05,
    // Clamp a dragged knot between its neighbours, so no two knots share a u.
    constrain: (q, i) => {
      const us = distinctKnots(ctx.params.pts.map((o) => o[0]!));
      const lo = i > 0 ? us[i - 1]! + MIN_GAP : U[0];
      const hi = i < us.length - 1 ? us[i + 1]! - MIN_GAP : U[1];
      return [Math.min(hi, Math.max(lo, q[0]!)), q[1]!];
    },
  });
  exercise(side, ctx, lagrangeLine);
  ctx.onParams(update);
  update();
}
