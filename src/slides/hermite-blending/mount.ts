import { HERMITE, blend, hermiteSpline } from '../../math';
import { Arrow } from '../../scene/marks/arrow';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import { Formula, num } from '../../scene/formula/formula';
import { Plot } from '../../scene/plot/plot';
import { color, type Scheme } from '../../scene/theme';
import { slider } from '../kit/controls';
import { split } from '../kit/layout';
import { equalUTicks } from '../kit/equal-u';
import { tangentRig } from '../kit/tangent-rig';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import '../kit/world-label.css'; // builds .world-label labels itself
import '../hermite/style.css';
import './style.css';
import txt from './demo-text';
import kitText from '../kit/text';

const B = { x: [-2.4, 2.4] as const, y: [-2, 2] as const };
/** The four blending functions, named as the lecture writes them; hues from the deck's palette. */
const NAMES = ['2u³ − 3u² + 1 (p1)', '−2u³ + 3u² (p2)', 'u³ − 2u² + u (p′1)', 'u³ − u² (p′2)'] as const;
const HUES: readonly Scheme[] = ['lagrange', 'hermite', 'catmullRom', 'bezier'];

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  new Formula(
    main,
    "P(u) = \\begin{bmatrix} 2u^3 - 3u^2 + 1 & -2u^3 + 3u^2 & u^3 - 2u^2 + u & u^3 - u^2 \\end{bmatrix} \\begin{bmatrix} p_1 \\\\ p_2 \\\\ p'_1 \\\\ p'_2 \\end{bmatrix}",
    true,
    'hermite-eqs formula-wide',
  );
  // a narrow column cannot hold the row of four blending functions: the same product written out as
  // its sum, which breaks after a +; each term braced so no line breaks inside its parentheses
  new Formula(
    main,
    "P(u) = \\nobreak {(2u^3 - 3u^2 + 1)\\,p_1} + {(-2u^3 + 3u^2)\\,p_2} + {(u^3 - 2u^2 + u)\\,p'_1} + {(u^3 - u^2)\\,p'_2}",
    true,
    'hermite-eqs formula-narrow',
  );
  const panel = ctx.stage.panel(main, {
    bounds: B,
    caption: txt.caption(kitText.tangentNote),
  });
  slider(side, ctx, 'u', { label: txt.parameter });
  const plot = new Plot(ctx.stage, side, {
    x: [0, 1],
    y: [-0.3, 1.05],
    xLabel: 'u',
    yLabel: txt.weight,
    yTicks: [0, 0.5, 1],
    className: 'hb-plot',
  });
  const hues = HUES.map((h) => color(h));
  NAMES.forEach((name, k) => plot.fn(name, hues[k]!, (u) => blend(HERMITE, u)[k]!, 120, 4));

  const curveLine = new CurveLine(200, { width: 5, color: color('hermite'), opacity: 0.45 });
  const weighted = hues.map((c) => new Arrow({ width: 5, color: c, onTop: true }));
  const origin = new Dots({ capacity: 1, size: 10, color: color('key') });
  const point = new Dots({ capacity: 1, size: 20, color: color('object') });
  panel.add(curveLine, origin, ...weighted, point);
  origin.setPoints([0, 0, 0]);
  const oLabel = document.createElement('span');
  oLabel.className = 'world-label';
  oLabel.textContent = 'O';
  oLabel.setAttribute('aria-hidden', 'true');
  panel.overlay.append(oLabel);

  tangentRig(panel, ctx, {
    points: 'p',
    tangents: 't',
    bounds: B,
    pointLabels: ['p1', 'p2'],
    tangentLabels: ['p′1', 'p′2'],
  });

  const live = new Formula(side, '', true, 'hermite-eqs');
  const ticks = equalUTicks(panel, ctx, 'ticks', { parent: side, maxSegments: 1 });

  const update = (): void => {
    const { u, p, t } = ctx.params;
    const curve = hermiteSpline(p, t);
    curveLine.setCurve(curve);
    ticks.set(curve);
    const w = blend(HERMITE, u);
    const geo = [p[0]!, p[1]!, t[0]!, t[1]!];
    // Tip to tail from the origin: O + w1 p1 + w2 p2 + w3 p′1 + w4 p′2 = P(u).
    const head = 14 / Math.max(1, panel.pixelsPerUnit());
    let at = [0, 0];
    geo.forEach((g, k) => {
      const next = [at[0]! + w[k]! * g[0]!, at[1]! + w[k]! * g[1]!];
      weighted[k]!.set(at, next, head);
      at = next;
    });
    const P = curve.at(u);
    point.setPoints([P[0]!, P[1]!, 0]);
    const [fx, fy] = panel.toBox([0, 0]);
    oLabel.style.left = `${fx * 100}%`;
    oLabel.style.top = `${fy * 100}%`;
    plot.cursor(u, `u = ${u.toFixed(2)}`);
    // The weights in their functions' colours, so the sum reads against the plot's legend.
    const term = (k: number, sym: string): string =>
      `${k > 0 ? (w[k]! < 0 ? '-' : '+') : w[k]! < 0 ? '-' : ''} \\textcolor{${hues[k]!}}{${num(Math.abs(w[k]!))}}\\,${sym}`;
    live.set(
      `\\begin{aligned}P(${num(u)}) &= ${term(0, 'p_1')} ${term(1, 'p_2')}\\\\ &\\quad ${term(2, "p'_1")} ${term(3, "p'_2")}\\\\ &= (${num(P[0]!)},\\ ${num(P[1]!)})\\end{aligned}`,
    );
    panel.describe(
      txt.describe(
        u,
        w.map((v) => num(v)),
        num(P[0]!),
        num(P[1]!),
      ),
    );
    panel.invalidate();
  };
  ctx.onParams(update);
  update();
}
