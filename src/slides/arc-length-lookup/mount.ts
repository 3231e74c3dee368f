import {
  arcLength,
  arcLengthTable,
  lookupSteps,
  newtonArcLengthInverse,
  preciseArcLengthTable,
  uAtArcLength,
  type Curve,
} from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import { Formula, num } from '../../scene/formula/formula';
import { color, surface } from '../../scene/theme';
import { ARC_BOUNDS, arcCurve, keyHandles } from '../kit/arc-keys';
import { ArcTableView } from '../kit/arc-table-view';
import { button, choices, slider } from '../kit/controls';
import { atStep, bullets, el, para, row, scientific, split } from '../kit/layout';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import { lookupHalf } from './exercise';
import { exercise } from '../kit/exercise/panel';
import { WorldLabel } from '../kit/world-label';
import './style.css';
import txt from './demo-text';

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  bullets(side, [...txt.bullets]);
  slider(side, ctx, 'target', { label: txt.target });
  slider(side, ctx, 'n', { label: txt.intervals });
  choices(side, ctx, 'mode', txt.lookup, txt.modes);
  const formula = new Formula(side, '');
  const answer = el('div', 'arc-answer', side);
  const errNearest = para(answer, '');
  const errLinear = para(answer, '');
  const errNewton = para(answer, '');
  atStep(ctx, answer, 1);

  const top = row(main);
  const path = ctx.stage.panel(top, {
    bounds: ARC_BOUNDS,
    caption: txt.pathCaption,
  });
  path.el.style.flex = '1.6';
  const box = el('div', 'arc-table-box arc-table-box-wide', top);
  const view = new ArcTableView(box, 12, txt.tableCaption);
  const buttons = el('div', 'button-row', box);
  const last = (): number =>
    lookupSteps(arcLengthTable(arcCurve(ctx.params.keys), ctx.params.n), sStar()).length - 1;
  button(buttons, txt.step, () =>
    ctx.set({ probe: Math.min(ctx.params.probe + 1, last()) }, { commit: true }),
  );
  button(buttons, txt.finish, () => ctx.set({ probe: last() }, { commit: true }));
  button(buttons, txt.restart, () => ctx.set({ probe: 0 }, { commit: true }));
  const stepText = para(box, '', 'arc-step');

  const faint = new CurveLine(300, { width: 4, color: surface().faint });
  const bracket = new CurveLine(120, { width: 10, color: color('accent'), opacity: 0.5 });
  const rows = new Dots({ capacity: 41, size: 11, color: color('linear') });
  const ends = new Dots({ capacity: 2, size: 18, color: color('accent') });
  const truth = new Dots({ capacity: 1, size: 30, ring: 5, color: color('uniformS') });
  // Bigger than a key's handle (22 px), and labelled: in Nearest mode the answer is a table row's
  // point, which can sit exactly under a key.
  const found = new Dots({ capacity: 1, size: 34, color: color('uniformU') });
  path.add(faint, bracket, rows, ends, truth, found);
  const foundLabel = new WorldLabel(path, '', color('uniformU'));

  let curve: Curve = arcCurve(ctx.params.keys);
  // s* in the table's own units (its total is a little short of the precise length)
  function sStar(): number {
    return ctx.params.target * arcLengthTable(arcCurve(ctx.params.keys), ctx.params.n).length;
  }

  const update = (): void => {
    const p = ctx.params;
    curve = arcCurve(p.keys);
    faint.setCurve(curve);
    const table = arcLengthTable(curve, p.n);
    const s = p.target * table.length;
    const steps = lookupSteps(table, s);
    const k = Math.min(p.probe, steps.length - 1);
    const { lo, hi } = steps[k]!;
    const done = hi - lo <= 1;
    view.set(table, [lo, hi]);
    const flat: number[] = [];
    for (let i = 0; i <= p.n; i++) flat.push(...curve.at(table.u[i]!), 0);
    rows.setPoints(flat, p.n + 1);
    const [a, b] = [curve.at(table.u[lo]!), curve.at(table.u[hi]!)];
    ends.setPoints([a[0]!, a[1]!, 0, b[0]!, b[1]!, 0], 2);
    bracket.setCurveRange(curve, table.u[lo]!, table.u[hi]!);
    const uTrue = uAtArcLength(preciseArcLengthTable(curve, 400), s, 'cubic');
    const pt = curve.at(uTrue);
    truth.setPoints([pt[0]!, pt[1]!, 0], 1);
    const uN = uAtArcLength(table, s, 'nearest');
    const uL = uAtArcLength(table, s, 'linear');
    // Newton–Raphson from the linear answer: the table gives the start, the precise integral the rest.
    const newton = newtonArcLengthInverse(curve, s, { start: uL });
    const u = p.mode === 'nearest' ? uN : p.mode === 'linear' ? uL : newton.u;
    const pf = curve.at(u);
    found.setPoints([pf[0]!, pf[1]!, 0], done ? 1 : 0);
    foundLabel.setVisible(done);
    foundLabel.set([pf[0]!, pf[1]! + 0.08], `u = ${num(u, 3)}`);
    const [sl, sh] = [table.s[lo]!, table.s[hi]!];
    if (k === 0) stepText.textContent = txt.search(num(s), p.n, num(sh));
    else {
      const prev = steps[k - 1]!;
      const mid = (prev.lo + prev.hi) >> 1;
      const sm = num(table.s[mid]!);
      stepText.textContent =
        lo === mid ? txt.below(k, mid, sm, num(s), lo, hi) : txt.above(k, mid, sm, num(s), lo, hi);
    }
    if (done)
      stepText.textContent +=
        txt.bracket(lo, hi) +
        (p.mode === 'linear'
          ? txt.interpolate(num(s - sl), num(sh - sl))
          : p.mode === 'nearest'
            ? txt.takeNearer
            : txt.newtonFrom(
                num(uL, 3),
                newton.steps.map((st, i) =>
                  txt.newtonStep(
                    i + 1,
                    num(st.u, 6),
                    st.kind !== 'newton',
                    scientific(Math.abs(st.residual)),
                  ),
                ),
              ));
    formula.set(
      !done
        ? `s_{${lo}} = ${num(sl)} \\le s^* = ${num(s)} \\le s_{${hi}} = ${num(sh)}`
        : p.mode === 'nearest'
          ? `u = u_{${s - sl <= sh - s ? lo : hi}} = ${num(uN, 3)}`
          : p.mode === 'newton'
            ? `u_{k+1} = u_k - \\frac{\\text{arclength}(0, u_k) - s^*}{\\lvert P'(u_k) \\rvert}`
            : `u = u_{${lo}} + \\frac{s^* - s_{${lo}}}{s_{${hi}} - s_{${lo}}}\\,(u_{${hi}} - u_{${lo}}) = ${num(uL, 3)}`,
    );
    const off = (x: number): string => num(Math.abs(arcLength(curve, 0, x) - s), 3);
    errNearest.textContent = txt.errNearest(num(uN, 3), num(Math.abs(uN - uTrue), 3), off(uN));
    errLinear.textContent = txt.errLinear(num(uL, 3), num(Math.abs(uL - uTrue), 3), off(uL));
    errNewton.textContent = txt.errNewton(
      newton.iterations,
      scientific(Math.abs(arcLength(curve, 0, newton.u) - s)),
    );
    path.describe(
      done
        ? txt.describeDone(num(s), p.n + 1, lo, hi, txt.modeNames[p.mode], num(u, 3), num(uTrue, 3))
        : txt.describeSearching(num(s), p.n + 1, k, lo, hi),
    );
    path.invalidate();
  };

  keyHandles([path], ctx, 'keys');
  exercise(side, ctx, lookupHalf, { answer: { key: 'ans', label: txt.yourU } });
  ctx.onParams(update);
  update();
}
