import {
  distanceGap,
  easeMeasures,
  largestGap,
  parabolicEase,
  sineEase,
  type EaseMeasures,
} from '../../math';
import { Plot } from '../../scene/plot/plot';
import { color } from '../../scene/theme';
import { clockBar } from '../kit/clock-bar';
import { knotHandles } from '../kit/knot-handles';
import { AccelerationPlot, niceCeil, REST } from '../kit/accel-plot';
import { scrubPlot } from '../kit/scrub';
import { fmt, PathRunner, quantity, quantityPlot } from '../kit/ease-views';
import { el, readout, row, split } from '../kit/layout';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import { easeOrder, ORDER_LABELS } from './exercise';
import { exercise } from '../kit/exercise/panel';
import { copyAs, easingItems } from '../kit/copy-as';
import { predict } from '../kit/predict';
import { gapAnswer } from './slide';
import '../kit/world-label.css'; // builds .world-label labels itself
import './style.css';
import txt from './demo-text';

/** The two copies of the path, one above the other: sine on top, parabolic below. */
const OFFSET = 0.42;
/** "parabolic lower": which ease has the smaller value of one measure (the numbers are in the table). */
function lower(sine: number, para: number, fewer = false): string {
  if (Math.abs(sine - para) < 5e-3) return txt.equal;
  return fewer ? txt.fewer(para < sine) : txt.lower(para < sine);
}

/**
 * The honest verdict: every measure, not peak |a| alone. The parabolic ease may have the lower peaks,
 * but its acceleration jumps four times (twice as often as the sine's), and a jump is what is felt.
 */
function verdict(s: EaseMeasures, p: EaseMeasures): string[] {
  const largest = (m: EaseMeasures): string => (m.largestJump === Infinity ? txt.vJumps : fmt(m.largestJump));
  return [
    txt.topSpeed(lower(s.peakVelocity, p.peakVelocity)),
    txt.peakA(lower(s.peakAcceleration, p.peakAcceleration)),
    txt.jumpsOfA(lower(s.jumps.length, p.jumps.length, true), largest(s), largest(p)),
  ];
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  const cs = color('sine');
  const cp = color('parabolic');
  const runner = new PathRunner(ctx.stage, main, {
    caption: txt.caption,
    runners: [
      { color: cs, offset: [0, OFFSET] },
      { color: cp, offset: [0, -OFFSET] },
    ],
    bounds: { x: [-1.9, 1.9], y: [-0.75, 0.78] },
    arrows: true,
  });
  for (const [text, y, c] of [
    [txt.sine, OFFSET, cs],
    [txt.parabolic, -OFFSET, cp],
  ] as const) {
    const tag = el('span', 'world-label ease-path-tag', runner.panel.overlay, text);
    tag.style.color = c;
    const [fx, fy] = runner.panel.toBox([-1.82, y + 0.28]);
    tag.style.left = `${fx * 100}%`;
    tag.style.top = `${fy * 100}%`;
  }
  const clock = ctx.stage.clock({ duration: 3, loop: true, autoplay: true, start: 0.25 });
  clockBar(main, clock);
  const plots = row(main);
  const x: [number, number] = [-REST, 1 + REST];
  const vPlot = quantityPlot(ctx.stage, plots, 'v', { x, y: [0, 2.2], caption: txt.vCaption });
  const accel = new AccelerationPlot(ctx.stage, plots, {
    y: [-7, 7],
    auto: true,
    caption: txt.aCaption,
    legend: true,
  });
  // The objects look alike: their gap, in units of the whole path, is what the eye cannot see.
  const gapPlot = new Plot(ctx.stage, plots, {
    x,
    y: [-0.05, 0.05],
    xLabel: 't',
    yLabel: 'Δs',
    caption: txt.gapCaption,
    legend: false,
  });
  let parabolic = parabolicEase(ctx.params.t1, ctx.params.t2);
  vPlot.fn(txt.sine, cs, quantity(sineEase, 'v'), 300);
  vPlot.fn(txt.parabolic, cp, quantity(parabolic, 'v'), 400);
  // The gap is the prediction's answer: drawn only once it is revealed (no points before).
  const GAP_SAMPLES = 400;
  const gapT = Array.from({ length: GAP_SAMPLES + 1 }, (_, i) => x[0] + ((x[1] - x[0]) * i) / GAP_SAMPLES);
  const revealed = (): boolean => ctx.print || ctx.step >= 1;
  const charts = [vPlot, accel.plot, gapPlot];

  const table = el('table', 'ease-peaks', side);
  el('caption', '', table, txt.peaksCaption);
  const head = el('tr', '', el('thead', '', table));
  for (const h of txt.headers) el('th', '', head, h);
  const body = el('tbody', '', table);
  const cells = (['sine', 'parabolic'] as const).map((name) => {
    const tr = el('tr', '', body);
    const th = el('th', '', tr, name === 'sine' ? txt.sine : txt.parabolic);
    th.style.color = name === 'sine' ? cs : cp;
    return [el('td', '', tr), el('td', '', tr), el('td', '', tr)] as const;
  });
  const judged = el('ul', 'ease-verdict', side);
  const lines = [0, 1, 2].map(() => el('li', '', judged));
  // t1 and t2 are dragged on v(t), where the parabolic ease's trapezoid bends (the side is full).
  knotHandles(vPlot, ctx, ['t1', 't2'], {
    color: cp,
    y: (p) => parabolicEase(p.t1, p.t2).v0,
    describe: (key, t) => txt.knotAt(key, fmt(t)),
  });
  const { answer } = predict(side, ctx, {
    question: txt.question,
    guess: { key: 'guess', legend: txt.atMost, labels: txt.gaps },
    verdict: (p) => {
      const g = Math.abs(largestGap(sineEase, parabolicEase(p.t1, p.t2)).gap);
      const right = gapAnswer(g);
      const mark = p.guess === '' ? '' : p.guess === right ? txt.right : txt.no;
      return txt.answer(mark, fmt(100 * g, 1));
    },
  });
  const lead = readout(answer, txt.largestGap);

  const draw = (t: number): void => {
    runner.draw(t);
    for (const p of charts) p.cursor(t);
  };
  const update = (): void => {
    const { t1, t2 } = ctx.params;
    parabolic = parabolicEase(t1, t2);
    vPlot.setFn(txt.parabolic, quantity(parabolic, 'v'));
    accel.set(txt.sine, cs, sineEase, 'above');
    accel.set(txt.parabolic, cp, parabolic, 'below');
    const g = largestGap(sineEase, parabolic);
    const r = niceCeil(Math.max(0.01, 1.2 * Math.abs(g.gap)));
    gapPlot.setRange({ y: [-r, r] });
    const dg = distanceGap(sineEase, parabolic);
    gapPlot.data('gap', cs, revealed() ? gapT : [], gapT.map(dg), 3);
    gapPlot.panel.setCaption(revealed() ? txt.gapRevealed : txt.gapHidden);
    runner.setProfile(0, sineEase, 16);
    runner.setProfile(1, parabolic, 16);
    const m = [easeMeasures(sineEase), easeMeasures(parabolic)] as const;
    m.forEach((e, i) => {
      cells[i]![0].textContent = fmt(e.peakVelocity, 3);
      cells[i]![1].textContent = fmt(e.peakAcceleration, 2);
      cells[i]![2].textContent = `${e.jumps.length}`;
    });
    const words = verdict(m[0], m[1]);
    words.forEach((w, i) => (lines[i]!.textContent = w));
    lead.set(txt.ahead(g.gap > 0, fmt(Math.abs(g.gap), 3), fmt(Math.abs(g.gap) * runner.length), fmt(g.t)));
    runner.panel.describe(txt.describe(fmt(t1), fmt(t2), words));
    if (revealed()) gapPlot.panel.describe(txt.describeGap(fmt(Math.abs(g.gap), 3), fmt(g.t)));
    draw(clock.t);
  };
  runner.scrub(clock, [txt.sine, txt.parabolic]);
  for (const p of charts) scrubPlot(p, clock);
  clock.onTick(draw);
  ctx.onStep(() => update());
  exercise(side, ctx, easeOrder, {
    choose: { key: 'order', legend: txt.gentlestFirst, labels: ORDER_LABELS },
  });
  copyAs(side, () => [
    ...easingItems(sineEase, txt.sine),
    ...easingItems(parabolicEase(ctx.params.t1, ctx.params.t2), txt.parabolic),
  ]);
  ctx.onParams(update);
  update();
}
