import { arcLength, constantSpeed, moveAlong, type Curve, type Motion } from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import { Formula, num } from '../../scene/formula/formula';
import { color, surface, type Scheme } from '../../scene/theme';
import { ARC_BOUNDS, arcCurve, keyHandles, SPEED_MAX, speedPlot } from '../kit/arc-keys';
import { clockBar } from '../kit/clock-bar';
import { scrubPath, scrubPlot } from '../kit/scrub';
import { describeWhenStill } from '../kit/describe-still';
import { slider } from '../kit/controls';
import { atStep, bullets, el, keepTogether, para, row, split } from '../kit/layout';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import './style.css';
import txt from './demo-text';

/** |P′(u)| axis: the default keys reach 8.2; dragged keys can go higher (drawn, clipped by the panel). */
/** The index k of the time step [k/n, (k+1)/n] that contains t (the last step at t = 1). */
function stepAt(t: number, n: number): number {
  return Math.min(n - 1, Math.max(0, Math.floor(t * n)));
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  bullets(side, [...txt.bullets]);
  const law = new Formula(side, '');
  para(side, txt.fraction, 'arc-note');
  slider(side, ctx, 'steps', { label: txt.steps });
  const stepOut = para(side, '', 'readout-value');
  para(side, txt.question, 'arc-question');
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
  const byU = make('uniformU', txt.byU);
  const byS = make('uniformS', txt.byS);
  const plot = speedPlot(ctx.stage, main, txt.plotCaption);
  plot.panel.el.style.flex = '1';
  const sDot = new Dots({ capacity: 1, size: 18, color: color('uniformS') });
  plot.panel.add(sDot);
  clockBar(main, clock);

  let curve: Curve = arcCurve(ctx.params.keys);
  let motion: Motion = moveAlong(curve, constantSpeed, { method: 'precise' });
  const d1 = new Float64Array(2);
  const speed = (u: number): number => {
    curve.derivativeInto(u, 1, d1);
    return Math.hypot(d1[0]!, d1[1]!);
  };

  // What depends on the state only, computed once per change (rebuild) and read by the tick: for
  // each time step k, where the uniform-s object starts and ends it (a, b), and the fraction of the
  // length each object covers in it (precise integrals, not the table); and the u at which the
  // uniform-u object has covered (j + ½) % of the path, so that the tick rounds to a whole percent
  // by counting, without integrating.
  let stepA = new Float64Array(0);
  let stepB = new Float64Array(0);
  let stepFracU = new Float64Array(0);
  let stepFracS = new Float64Array(0);
  const halfPercents = new Float64Array(100);
  const percentOfPath = (u: number): number => {
    let lo = 0;
    let hi = halfPercents.length;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (halfPercents[mid]! <= u) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  };
  const measure = (n: number): void => {
    const L = motion.length;
    stepA = new Float64Array(n);
    stepB = new Float64Array(n);
    stepFracU = new Float64Array(n);
    stepFracS = new Float64Array(n);
    for (let k = 0; k < n; k++) {
      const t1 = k / n;
      const t2 = (k + 1) / n;
      const a = motion.uAt(t1);
      const b = motion.uAt(t2);
      stepA[k] = a;
      stepB[k] = b;
      stepFracU[k] = L > 0 ? arcLength(curve, t1, t2) / L : 0;
      stepFracS[k] = L > 0 ? arcLength(curve, a, b) / L : 0;
    }
    for (let j = 0; j < halfPercents.length; j++)
      halfPercents[j] = L > 0 ? motion.uAt((j + 0.5) / 100) : Infinity;
  };

  const pU = new Float64Array(3);
  const pS = new Float64Array(3);
  const speedMark = new Float64Array(3);
  /** The step whose texts are on screen (-1: none yet, or the state changed), and the tags' texts. */
  let shownStep = -1;
  let tagU = '';
  let tagS = '';
  const drawFrame = (t: number): void => {
    const n = ctx.params.steps;
    const k = stepAt(t, n);
    const t1 = k / n;
    const t2 = (k + 1) / n;
    const u = motion.uAt(t);
    curve.atInto(t, pU);
    curve.atInto(u, pS);
    byU.mover.setPoints(pU, 1);
    byS.mover.setPoints(pS, 1);
    byU.piece.setCurveRange(curve, t1, t2);
    byS.piece.setCurveRange(curve, stepA[k]!, stepB[k]!);
    const fracU = stepFracU[k]!;
    const fracS = stepFracS[k]!;
    if (k !== shownStep) {
      shownStep = k;
      law.set(`u_2 - u_1 = ${num(t2 - t1)} \\;\\neq\\; s(u_2) - s(u_1) = ${num(fracU)}`);
      stepOut.textContent = keepTogether(
        txt.step(num(t2 - t1), Math.round(100 * fracU), Math.round(100 * fracS)),
      );
    }
    const textU = txt.tag(t.toFixed(2), percentOfPath(t));
    if (textU !== tagU) byU.tag.textContent = tagU = textU;
    const textS = txt.tag(u.toFixed(2), Math.round(100 * t));
    if (textS !== tagS) byS.tag.textContent = tagS = textS;
    plot.cursor(t, `u = t = ${t.toFixed(2)}`);
    plot.worldInto(u, Math.min(SPEED_MAX, speed(u)), speedMark);
    sDot.setPoints(speedMark, 1);
    byU.panel.invalidate();
    byS.panel.invalidate();
  };
  const describe = describeWhenStill(clock, byU.panel, (t) => {
    const k = stepAt(t, ctx.params.steps);
    return txt.describe(
      t.toFixed(2),
      num(speed(t)),
      num(motion.length),
      Math.round(100 * stepFracU[k]!),
      Math.round(100 * stepFracS[k]!),
    );
  });

  const rebuild = (): void => {
    const p = ctx.params;
    curve = arcCurve(p.keys);
    motion = moveAlong(curve, constantSpeed, { method: 'precise' });
    const L = motion.length;
    measure(p.steps);
    shownStep = -1;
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
    answer.textContent = txt.answer(best + 1, num(lens[best]!), num(L), segs);
    if (plotReady) {
      plot.setFn('|P′(u)|', speed);
      plot.setFn(txt.average, () => L);
    } else {
      plot.fn('|P′(u)|', color('uniformU'), speed, 300);
      plot.fn(txt.average, surface().faint, () => L, 2, 3);
      plotReady = true;
    }
    drawFrame(clock.t);
    for (const o of objects) o.place();
    describe();
  };

  let plotReady = false;
  const objects = [
    scrubPath(byU.panel, clock, {
      at: (t, out) => void curve.atInto(t, out),
      label: txt.scrubU,
    }),
    scrubPath(byS.panel, clock, {
      at: (t, out) => void motion.atInto(t, out),
      label: txt.scrubS,
    }),
  ];
  scrubPlot(plot, clock);
  keyHandles([byU.panel, byS.panel], ctx, 'keys');
  clock.onTick(drawFrame);
  ctx.onParams(rebuild);
  rebuild();
}
