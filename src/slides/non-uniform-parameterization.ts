import { arcLength, constantSpeed, moveAlong, type Curve, type Motion } from '../math';
import { CurveLine } from '../scene/curveline';
import { Dots } from '../scene/dots';
import { Formula, num } from '../scene/formula';
import { Plot } from '../scene/plot';
import { color, surface, type Scheme } from '../scene/theme';
import { ARC_BOUNDS, arcCurve, arcKeysParam, keyHandles } from './kit/arc-keys';
import { clockBar } from './kit/clockbar';
import { slider } from './kit/controls';
import { atStep, bullets, el, para, row, split } from './kit/layout';
import { int } from './params';
import { defineSlide } from './types';
import './non-uniform-parameterization.css';

/** |P′(u)| axis: the default keys reach 8.2; dragged keys can go higher (drawn, clipped by the panel). */
const SPEED_MAX = 12;

/** The time step [k/n, (k+1)/n] that contains t (the last step at t = 1). */
export function stepAt(t: number, n: number): [number, number] {
  const k = Math.min(n - 1, Math.max(0, Math.floor(t * n)));
  return [k / n, (k + 1) / n];
}

export default defineSlide({
  id: 'non-uniform-parameterization',
  title: 'Non-uniformity in Parametrization',
  notes: `Generally, equally spaced samples in parameter space are not equally spaced along the curve. Two copies of one curve, one clock: on the left the object moves with uniform u (u = t), on the right with uniform arc length. The dots are equal steps of time; the thick piece is what each object covers in the current step.

Press K and watch: left, the object crawls near the close keys and races through the long segment; right, it moves evenly. Drag any key (on either copy, they are the same keys) and watch the left spacing change. Below, the speed |P′(u)|: how much path one unit of u buys. Where it is above the average L, uniform u runs fast.

Ask first: in which segment does the uniform-u object run fastest, and why? (The longest one: every segment of the spline gets the same Δu = 1/4, whatever its length.) Then reveal the answer.`,
  params: {
    keys: arcKeysParam(),
    steps: int(10, 4, 24, 'equal time steps'),
  },
  steps: 1,
  mount(ctx) {
    const { main, side } = split(ctx.root);
    bullets(side, ['Generally, equally spaced samples in parameter space are not equally spaced along the curve']);
    const law = new Formula(side, '');
    para(side, 's measured as a fraction of the length L, over the current time step.', 'arc-note');
    slider(side, ctx, 'steps', { label: 'Dots at equal steps Δt' });
    const stepOut = para(side, '', 'readout-value');
    para(side, 'Predict: in which segment does the uniform-u object run fastest? Why?', 'arc-question');
    const answer = para(side, '', 'arc-answer');
    atStep(ctx, answer, 1);

    const copies = row(main);
    copies.style.flex = '1.5';
    const clock = ctx.stage.clock({ duration: 6, loop: true, autoplay: true, start: 0.55 });
    const make = (scheme: Scheme, caption: string) => {
      const panel = ctx.stage.panel(copies, { bounds: ARC_BOUNDS, caption });
      const tag = el('span', 'arc-tag', panel.overlay);
      tag.style.color = color(scheme);
      const path = new CurveLine(300, { width: 4, color: surface().faint });
      const piece = new CurveLine(60, { width: 9, color: color(scheme), opacity: 0.55 });
      const marks = new Dots({ capacity: 32, size: 14, color: color(scheme) });
      const mover = new Dots({ capacity: 1, size: 28, color: color(scheme) });
      panel.add(path, piece, marks, mover);
      return { panel, tag, path, piece, marks, mover };
    };
    const byU = make('uniformU', 'Uniform u: u = t');
    const byS = make('uniformS', 'Uniform arc length: s = L·t');
    const plot = new Plot(ctx.stage, main, {
      x: [0, 1],
      y: [0, SPEED_MAX],
      xLabel: 'u',
      yLabel: '|P′(u)|',
      caption: 'Speed along the curve per unit of u',
    });
    plot.panel.el.style.flex = '1';
    const sDot = new Dots({ capacity: 1, size: 18, color: color('uniformS') });
    plot.panel.add(sDot);
    clockBar(main, clock);

    let curve: Curve = arcCurve(ctx.params.keys);
    let motion: Motion = moveAlong(curve, constantSpeed, { method: 'precise' });
    const speed = (u: number): number => Math.hypot(...curve.derivative(u));

    const drawFrame = (t: number): void => {
      const n = ctx.params.steps;
      const L = motion.length;
      const [t1, t2] = stepAt(t, n);
      const pU = curve.at(t);
      const st = motion.stages(t);
      byU.mover.setPoints([pU[0]!, pU[1]!, 0], 1);
      byS.mover.setPoints([st.point[0]!, st.point[1]!, 0], 1);
      byU.piece.setCurveRange(curve, t1, t2);
      const [a, b] = [motion.uAt(t1), motion.uAt(t2)];
      byS.piece.setCurveRange(curve, a, b);
      // this time step, measured along the curve as a fraction of L (precise integral, not the table)
      const fracU = L > 0 ? arcLength(curve, t1, t2) / L : 0;
      const fracS = L > 0 ? arcLength(curve, a, b) / L : 0;
      law.set(
        `u_2 - u_1 = ${num(t2 - t1)} \\;\\neq\\; s(u_2) - s(u_1) = ${num(fracU)}`,
      );
      byU.tag.textContent = `u = ${t.toFixed(2)}, ${Math.round(100 * (L > 0 ? arcLength(curve, 0, t) / L : 0))} % of the path`;
      byS.tag.textContent = `u = ${st.u.toFixed(2)}, ${Math.round(100 * t)} % of the path`;
      stepOut.textContent = (`In this step Δt = ${num(t2 - t1)}, uniform u covers ${Math.round(100 * fracU)} %, uniform s ${Math.round(100 * fracS)} % of the path`);
      plot.cursor(t, `u = t = ${t.toFixed(2)}`);
      sDot.setPoints([...plot.world(st.u, Math.min(SPEED_MAX, speed(st.u))), 0], 1);
      byU.panel.describe(
        `At t = ${t.toFixed(2)}: the uniform-u object is at u = ${t.toFixed(2)} where the speed |P′(u)| is ${num(speed(t))} (average ${num(L)}); in this time step it covers ${Math.round(100 * fracU)} % of the path, the uniform arc-length object ${Math.round(100 * fracS)} %.`,
      );
      byU.panel.invalidate();
      byS.panel.invalidate();
    };

    const rebuild = (): void => {
      const p = ctx.params;
      curve = arcCurve(p.keys);
      motion = moveAlong(curve, constantSpeed, { method: 'precise' });
      const L = motion.length;
      for (const c of [byU, byS]) c.path.setCurve(curve);
      const fu: number[] = [];
      const fs: number[] = [];
      for (let k = 0; k <= p.steps; k++) {
        const q = curve.at(k / p.steps);
        const r = motion(k / p.steps);
        fu.push(q[0]!, q[1]!, 0);
        fs.push(r[0]!, r[1]!, 0);
      }
      byU.marks.setPoints(fu, p.steps + 1);
      byS.marks.setPoints(fs, p.steps + 1);
      // the answer follows the keys: the fastest segment is the longest, since each gets Δu = 1/4
      const segs = p.keys.length - 1;
      const lens = Array.from({ length: segs }, (_, i) => arcLength(curve, i / segs, (i + 1) / segs));
      const best = lens.indexOf(Math.max(...lens));
      answer.textContent = `Key ${best + 1} to key ${best + 2}, the longest segment (length ${num(lens[best]!)} of ${num(L)}). Each of the ${segs} segments gets the same Δu = 1/${segs} of parameter whatever its length, so there |P′(u)| is highest.`;
      if (plotReady) {
        plot.setFn('|P′(u)|', speed);
        plot.setFn('average L', () => L);
      } else {
        plot.fn('|P′(u)|', color('uniformU'), speed, 300);
        plot.fn('average L', surface().faint, () => L, 2, 3);
        plotReady = true;
      }
      handles.sync();
      drawFrame(clock.t);
    };

    let plotReady = false;
    const handles = keyHandles(
      [byU.panel, byS.panel],
      () => ctx.params.keys,
      (keys, commit) => ctx.set({ keys }, { commit }),
    );
    clock.onTick(drawFrame);
    ctx.onParams(rebuild);
    rebuild();
    return { dispose: () => handles.dispose() };
  },
});
