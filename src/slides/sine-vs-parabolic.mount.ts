import { parabolicEase, peakAcceleration, peakVelocity, sineEase, type SpeedProfile } from '../math';
import { color } from '../scene/theme';
import { clockBar } from './kit/clock-bar';
import { slider } from './kit/controls';
import { fmt, PathRunner, quantity, quantityPlot, type Quantity } from './kit/ease-views';
import { el, para, readout, row, split } from './kit/layout';
import type slide from './sine-vs-parabolic';
import type { SlideContext, SlideInstance } from './types';
import { easeOrder, ORDER_LABELS } from './exercises/eases';
import { exercise } from './kit/exercise';
import './kit/world-label.css'; // builds .world-label labels itself
import './sine-vs-parabolic.css';

/** The two copies of the path, one above the other: sine on top, parabolic below. */
const OFFSET = 0.42;
const QUANTITIES: readonly Quantity[] = ['s', 'v', 'a'];
/** Which ease is gentler on each measure (smaller peak), in words for the readout and the description. */
function compareProfiles(sine: SpeedProfile, para: SpeedProfile): { velocity: string; acceleration: string } {
  const word = (a: number, b: number): string => (Math.abs(a - b) < 5e-3 ? 'equal' : a < b ? 'sine lower' : 'parabolic lower');
  return {
    velocity: word(peakVelocity(sine), peakVelocity(para)),
    acceleration: word(peakAcceleration(sine), peakAcceleration(para)),
  };
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const cs = color('sine');
  const cp = color('parabolic');
  const runner = new PathRunner(ctx.stage, main, {
    caption: 'One path, one clock: sine (top) and parabolic (bottom) in lockstep',
    runners: [
      { color: cs, offset: [0, OFFSET] },
      { color: cp, offset: [0, -OFFSET] },
    ],
    bounds: { x: [-1.9, 1.9], y: [-0.75, 0.78] },
  });
  for (const [text, y, c] of [['sine', OFFSET, cs], ['parabolic', -OFFSET, cp]] as const) {
    const tag = el('span', 'world-label ease-path-tag', runner.panel.overlay, text);
    tag.style.color = c;
    const [fx, fy] = runner.panel.toBox([-1.82, y + 0.28]);
    tag.style.left = `${fx * 100}%`;
    tag.style.top = `${fy * 100}%`;
  }
  const clock = ctx.stage.clock({ duration: 3, loop: true, autoplay: true, start: 0.25 });
  clockBar(main, clock);
  const plots = row(main);
  const ranges: Record<Quantity, [number, number]> = { s: [0, 1], v: [0, 2.2], a: [-10, 10] };
  const charts = QUANTITIES.map((q) => quantityPlot(ctx.stage, plots, q, { y: ranges[q], caption: `${q}(t)` }));
  let parabolic = parabolicEase(ctx.params.t1, ctx.params.t2);
  charts.forEach((p, i) => {
    p.fn('sine', cs, quantity(sineEase, QUANTITIES[i]!), 300);
    p.fn('parabolic', cp, quantity(parabolic, QUANTITIES[i]!), 400);
  });

  const table = el('table', 'ease-peaks', side);
  el('caption', '', table, 'Peaks of each ease');
  const head = el('tr', '', el('thead', '', table));
  for (const h of ['ease', 'peak v', 'peak |a|']) el('th', '', head, h);
  const body = el('tbody', '', table);
  const cells = (['sine', 'parabolic'] as const).map((name) => {
    const tr = el('tr', '', body);
    const th = el('th', '', tr, name);
    th.style.color = name === 'sine' ? cs : cp;
    return [el('td', '', tr), el('td', '', tr)] as const;
  });
  const verdict = readout(side, 'Gentler');
  slider(side, ctx, 't1', { label: 't1 (parabolic)' });
  slider(side, ctx, 't2', { label: 't2 (parabolic)' });
  const gap = readout(side, 'Now');
  para(side, 'Both reach s = 1 at t = 1: the same distance in the same time.', 'ease-note');

  const draw = (t: number): void => {
    runner.draw(t);
    for (const p of charts) p.cursor(t);
    const d = (sineEase.distance(t) - parabolic.distance(t)) * runner.length;
    gap.set(Math.abs(d) < 5e-3 ? 'side by side' : `${d > 0 ? 'sine' : 'parabolic'} ahead by ${fmt(Math.abs(d))} m`);
  };
  const update = (): void => {
    const { t1, t2 } = ctx.params;
    parabolic = parabolicEase(t1, t2);
    charts.forEach((c, i) => c.setFn('parabolic', quantity(parabolic, QUANTITIES[i]!)));
    runner.setProfile(0, sineEase, 16);
    runner.setProfile(1, parabolic, 16);
    const peaks = [sineEase, parabolic].map((e) => [peakVelocity(e), peakAcceleration(e)]);
    peaks.forEach(([v, a], i) => {
      cells[i]![0].textContent = fmt(v!, 3);
      cells[i]![1].textContent = fmt(a!, 2);
    });
    const cmp = compareProfiles(sineEase, parabolic);
    verdict.set(`top speed: ${cmp.velocity}; acceleration: ${cmp.acceleration}`);
    runner.panel.describe(
      `Sine ease: peak velocity ${fmt(peaks[0]![0]!, 3)}, peak acceleration ${fmt(peaks[0]![1]!)}. ` +
        `Parabolic ease with t1 = ${fmt(t1)}, t2 = ${fmt(t2)}: peak velocity ${fmt(peaks[1]![0]!, 3)}, peak acceleration ${fmt(peaks[1]![1]!)}. ` +
        `Top speed: ${cmp.velocity}; acceleration: ${cmp.acceleration}.`,
    );
    draw(clock.t);
  };
  clock.onTick(draw);
  exercise(side, ctx, easeOrder, { choose: { key: 'order', legend: 'Gentlest first', labels: ORDER_LABELS } });
  ctx.onParams(update);
  update();
}
