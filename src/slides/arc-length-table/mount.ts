import {
  arcLength,
  arcLengthTable,
  constantSpeed,
  moveAlong,
  positionErrors,
  speedSamples,
  type ArcLengthTable,
  type Curve,
  type PositionErrors,
} from '../../math';
import { CurveLine } from '../../scene/marks/curve-line';
import { Dots } from '../../scene/marks/dots';
import { num } from '../../scene/formula/formula';
import { Plot } from '../../scene/plot/plot';
import { Polyline } from '../../scene/marks/polyline';
import { color, surface } from '../../scene/theme';
import { ARC_BOUNDS, arcCurve, keyHandles } from '../kit/arc-keys';
import { ArcTableView } from '../kit/arc-table-view';
import { bullets, el, para, readout, row, scientific, split } from '../kit/layout';
import { MAX_N, SAMPLE_STOPS } from './slide';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import { tableSamples } from './exercise';
import { exercise } from '../kit/exercise/panel';
import './style.css';
import txt from './demo-text';

/** Errors below this are drawn on the floor of the log plot (a zero-length curve has error 0). */
const ERR_FLOOR = 1e-9;
/** The error plot's lines: the total length's error, and the position's with and without Newton. */
const ERR_LINES = [
  { name: 'length', scheme: 'linear' },
  { name: 'linear', scheme: 'uniformU' },
  { name: 'newton', scheme: 'catmullRom' },
] as const;
/** Index of the stop nearest to n on the log scale (a URL may carry any N). */
function nearestStop(n: number): number {
  let best = 0;
  SAMPLE_STOPS.forEach((s, i) => {
    if (Math.abs(Math.log(s / n)) < Math.abs(Math.log(SAMPLE_STOPS[best]! / n))) best = i;
  });
  return best;
}

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  bullets(side, [...txt.bullets]);
  // N on a log scale: an index into SAMPLE_STOPS, written back to the param n
  const wrap = el('div', 'control control-slider', side);
  const lab = el('label', '', wrap, txt.samples);
  const input = el('input', '', wrap);
  input.type = 'range';
  input.id = `arc-n-${Math.random().toString(36).slice(2, 8)}`;
  lab.htmlFor = input.id;
  input.min = '0';
  input.max = String(SAMPLE_STOPS.length - 1);
  input.step = '1';
  const out = el('output', 'control-value', wrap);
  const setN = (commit: boolean): void => ctx.set({ n: SAMPLE_STOPS[input.valueAsNumber]! }, { commit });
  input.addEventListener('input', () => setN(false));
  input.addEventListener('change', () => setN(true));
  const totals = readout(side, txt.table);
  const precise = readout(side, txt.precise);
  const errOut = para(side, '', 'arc-result');
  // The error felt: the speed |dP/dt| of constant-speed motion (s = t) through a table of N rows with
  // the lecture's linear lookup, against the precise inversion (which holds it at L).
  const feltBox = el('div', 'arc-felt', side);
  const felt = new Plot(ctx.stage, feltBox, {
    x: [0, 1],
    y: [0, 8],
    xLabel: 't',
    yLabel: '|dP/dt|',
    caption: txt.feltCaption,
    legend: true,
    flat: true,
  });
  const FELT_N = [10, 50, 200] as const;
  const feltColors = [color('uniformU'), color('natural'), color('linear')];
  const feltOut = readout(side, txt.positionOff);
  const feltNewton = readout(side, txt.afterNewton);

  const top = row(main);
  top.style.flex = '1.4';
  const path = ctx.stage.panel(top, { bounds: ARC_BOUNDS, caption: txt.pathCaption });
  path.el.style.flex = '1.6';
  const tableBox = el('div', 'arc-table-box', top);
  const view = new ArcTableView(tableBox, 12, txt.tableCaption);
  const plot = new Plot(ctx.stage, main, {
    x: [2, MAX_N],
    y: [ERR_FLOOR, 10],
    logX: true,
    logY: true,
    // every other decade: eleven labels would touch on this height
    yTicks: [1e-9, 1e-7, 1e-5, 1e-3, 0.1, 10],
    yTickLabels: ['10⁻⁹', '10⁻⁷', '10⁻⁵', '10⁻³', '0.1', '10'],
    xLabel: 'N',
    yLabel: txt.error,
    caption: txt.plotCaption,
    legend: false, // its 3-decimal readout would say 0.000 for N > 100; the side gives the errors
  });
  // A legend without readouts (the plot's own reads 3 decimals), the plot's look (scene/plot/plot.css).
  const legend = el('ul', 'legend', plot.panel.el);
  plot.panel.el.insertBefore(legend, plot.panel.view);
  for (const line of ERR_LINES) {
    const li = el('li', '', legend);
    el('span', 'swatch', li).style.background = color(line.scheme);
    el('span', '', li, txt.lines[line.name]);
  }

  const faint = new CurveLine(400, { width: 8, color: surface().faint, opacity: 0.5 });
  const chords = new Polyline({ capacity: MAX_N + 1, width: 3, color: color('linear') });
  const samples = new Dots({ capacity: MAX_N + 1, size: 11, color: color('uniformU') });
  path.add(faint, chords, samples);
  const mark = new Dots({ capacity: 1, size: 20, color: color('linear') }); // on the length line
  plot.panel.add(mark);
  const buf = new Float32Array((MAX_N + 1) * 3);
  let curve: Curve = arcCurve(ctx.params.keys);
  // Per key layout: the position errors at every stop (positionErrors: Newton to the exact inverse).
  let errors: PositionErrors | null = null;
  let errorsKeys: unknown = null;

  const update = (): void => {
    const p = ctx.params;
    const n = p.n;
    curve = arcCurve(p.keys);
    faint.setCurve(curve);
    const table: ArcLengthTable = arcLengthTable(curve, n);
    for (let i = 0; i <= n; i++) curve.atInto(table.u[i]!, buf, 3 * i);
    for (let i = 0; i <= n; i++) buf[3 * i + 2] = 0;
    chords.setPoints(buf, n + 1);
    samples.setPoints(buf, n + 1);
    samples.setSize(n > 200 ? 6 : n > 50 ? 8 : 11);
    view.set(table);
    const L = arcLength(curve);
    const err = L - table.length;
    const errs = SAMPLE_STOPS.map((m) => Math.max(ERR_FLOOR, L - arcLengthTable(curve, m).length));
    if (p.keys !== errorsKeys || !errors) {
      errors = positionErrors(curve, SAMPLE_STOPS);
      errorsKeys = p.keys;
    }
    const floor = (e: readonly number[]): number[] => e.map((v) => Math.max(ERR_FLOOR, v));
    const lines = [errs, floor(errors.linear), floor(errors.newton)];
    ERR_LINES.forEach((line, i) =>
      plot.data(txt.lines[line.name], color(line.scheme), SAMPLE_STOPS, lines[i]!),
    );
    mark.setPoints([...plot.world(n, Math.max(ERR_FLOOR, err)), 0], 1);
    const k = (SAMPLE_STOPS as readonly number[]).indexOf(n);
    const here =
      k >= 0 ? { linear: [errors.linear[k]!], newton: [errors.newton[k]!] } : positionErrors(curve, [n]);
    feltOut.set(`N = ${n}: ${scientific(here.linear[0]!)} m`);
    feltNewton.set(`${scientific(here.newton[0]!)} m`);
    plot.cursor(n, `N = ${n}`);
    const stop = nearestStop(n);
    if (input.valueAsNumber !== stop) input.value = String(stop);
    out.textContent = String(n);
    input.setAttribute('aria-valuetext', txt.samplesValue(n));
    totals.set(txt.totals(n, num(table.length, 4)));
    precise.set(`arcLength = ${num(L, 4)}`);
    errOut.textContent = txt.errorValue(scientific(err), num(L > 0 ? (100 * err) / L : 0, 3));
    path.describe(txt.describe(n, num(table.length, 4), num(L, 4), scientific(err)));
    path.invalidate();
  };

  keyHandles([path], ctx, 'keys');
  exercise(side, ctx, tableSamples);
  const updateFelt = (): void => {
    feltKeys = ctx.params.keys;
    const curve = arcCurve(ctx.params.keys);
    const precise = moveAlong(curve, constantSpeed, { method: 'precise', samples: 200 });
    const L = precise.length;
    felt.setRange({ y: [0, Math.max(2, Math.ceil(1.6 * L))] });
    // Exact speeds (|P′| · du/ds · L), every row's start, middle and end: each jump a step, none missed.
    // The precise line goes first, underneath: N = 200 lies almost on it and must stay visible.
    const exact = speedSamples(precise, 1);
    felt.data(txt.preciseSeries, color('uniformS'), exact.t, exact.v, 3);
    const worst = FELT_N.map((n, i) => {
      const m = moveAlong(curve, constantSpeed, { method: 'table', samples: n });
      const { t, v } = speedSamples(m, 1);
      felt.data(`N = ${n}`, feltColors[i]!, t, v, 3);
      return v.reduce((w, x) => Math.max(w, Math.abs(x - m.length)), 0);
    });
    felt.panel.describe(
      txt.describeFelt(
        num(L),
        FELT_N.map((n, i) => [num((100 * worst[i]!) / Math.max(L, 1e-12), 1), n] as const),
      ),
    );
  };
  // Only the keys change this plot (N of the slider is the other table): a key drag redraws it.
  let feltKeys: unknown = null;
  ctx.onParams((p) => {
    if (p.keys !== feltKeys) updateFelt();
  });
  updateFelt();
  ctx.onParams(update);
  update();
}
