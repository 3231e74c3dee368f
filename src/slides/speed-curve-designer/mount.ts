import {
  monotoneSpeedCurve,
  parabolicEase,
  presetPoints,
  PRESETS,
  sineEase,
  type MonotoneSpeedCurve,
} from '../../math';
import { Dots } from '../../scene/marks/dots';
import { Handle } from '../../scene/marks/handle';
import { color } from '../../scene/theme';
import { clockBar } from '../kit/clock-bar';
import { AccelerationPlot, niceCeil } from '../kit/accel-plot';
import { button, toggle } from '../kit/controls';
import { scrubPlot } from '../kit/scrub';
import { fmt, PathRunner, quantity, quantityPlot } from '../kit/ease-views';
import { el, para, readout, row, split } from '../kit/layout';
import { MAX_POINTS } from './slide';
import type slide from './slide';
import type { SlideContext, SlideInstance } from '../types';
import { copyAs, easingItems } from '../kit/copy-as';
import '../kit/world-label.css'; // builds .world-label tags itself
import './style.css';
import txt from './demo-text';

/** Smallest gap in t between neighbours, so t increases strictly (the interpolant needs it). */
const GAP = 0.02;
/**
 * Any list of inner (t, s) points → a valid one for monotoneSpeedCurve: sorted by t, t strictly
 * inside (0, 1) and at least GAP apart, s in [0, 1] and never decreasing. (A URL may hold anything.)
 */
function sanitizeSpeedPoints(pts: readonly (readonly number[])[]): number[][] {
  const sorted = pts
    .filter((p) => p.length === 2 && p.every(Number.isFinite))
    .map((p) => [p[0]!, p[1]!])
    .sort((a, b) => a[0]! - b[0]!)
    .slice(0, MAX_POINTS);
  const n = sorted.length;
  let prevT = 0;
  let prevS = 0;
  return sorted.map(([t, s], i) => {
    const hi = 1 - GAP * (n - i); // leave room for the points still to come
    const tt = Math.min(hi, Math.max(prevT + GAP, t!));
    const ss = Math.min(1, Math.max(prevS, s!));
    prevT = tt;
    prevS = ss;
    return [round4(tt), round4(ss)];
  });
}
const round4 = (v: number): number => Math.round(v * 1e4) / 1e4;
/** The exported file: the interpolant's name and every point, ends included. */
function speedCurveJson(inner: readonly (readonly number[])[]): string {
  const all = [[0, 0], ...inner.map((p) => [p[0]!, p[1]!]), [1, 1]];
  return JSON.stringify({ type: 'monotone-cubic', points: all });
}
/** A new point in the widest gap in t, halfway in t and in s. */
function addSpeedPoint(inner: readonly (readonly number[])[]): number[][] {
  const all = [[0, 0], ...inner, [1, 1]];
  let best = 0;
  for (let i = 1; i < all.length - 1; i++)
    if (all[i + 1]![0]! - all[i]![0]! > all[best + 1]![0]! - all[best]![0]!) best = i;
  const a = all[best]!;
  const b = all[best + 1]!;
  const next = inner.map((p) => [...p]);
  next.splice(best, 0, [(a[0]! + b[0]!) / 2, (a[1]! + b[1]!) / 2]);
  return sanitizeSpeedPoints(next);
}

/** The race's lanes: the opponents' copies of the path sit this far above and below yours. */
const LANE = 0.42;
/** The race's opponents: the lecture's two eases at their slide defaults. */
const PARABOLIC = parabolicEase(0.3, 0.7);

export default function mount(ctx: SlideContext<typeof slide.params>): SlideInstance | void {
  const { main, side } = split(ctx.root);
  // Blue for your curve: the accent is the parabolic ease's orange, and the race needs three hues.
  const c = color('hermite');
  const cs = color('sine');
  const cp = color('parabolic');
  // One path, three objects on one clock: yours, the sine ease and the parabolic ease.
  // The race in three lanes (sine above, parabolic below): on one path the two eases, never more than
  // 1.3 % apart, hid each other, and yours hid both whenever it was close.
  const runner = new PathRunner(ctx.stage, main, {
    caption: txt.caption,
    runners: [{ color: cs, offset: [0, LANE] }, { color: cp, offset: [0, -LANE] }, { color: c }],
    bounds: { x: [-1.9, 1.9], y: [-0.78, 0.8] },
  });
  // Each name above its lane's left end (which sits 0.22 below the lane), placed again on every layout
  // (the panel's shown rectangle follows its size).
  const lanes = [
    [txt.lanes.sine, LANE, cs],
    [txt.lanes.parabolic, -LANE, cp],
    [txt.lanes.yours, 0, c],
  ] as const;
  const tags = lanes.map(([text, , col]) => {
    const tag = el('span', 'world-label ease-path-tag', runner.panel.overlay, text);
    tag.style.color = col;
    return tag;
  });
  const placeTags = (): void =>
    lanes.forEach(([, y], i) => {
      const [fx, fy] = runner.panel.toBox([-1.9, y]);
      tags[i]!.style.left = `${fx * 100}%`;
      tags[i]!.style.top = `${fy * 100}%`;
    });
  runner.panel.onLayout(placeTags);
  placeTags();
  runner.setProfile(0, sineEase, 1);
  runner.setProfile(1, PARABOLIC, 1);
  const clock = ctx.stage.clock({ duration: 3, loop: true, autoplay: true, start: 0.4 });
  clockBar(main, clock);
  const plots = row(main);
  const sPlot = quantityPlot(ctx.stage, plots, 's', { caption: txt.sCaption, legend: false });
  // The v axis ranges itself to the curve's peak (a steep stretch can reach 10 and more).
  const vPlot = quantityPlot(ctx.stage, plots, 'v', { y: [0, 2], caption: txt.vCaption, legend: false });
  // Every knot is a step; only the largest is labelled (the side column lists how many).
  let largest = -1;
  const accel = new AccelerationPlot(ctx.stage, plots, {
    y: [-10, 10],
    auto: true,
    caption: txt.aCaption,
    label: (j) =>
      j.t === largest ? `${j.after > j.before ? '+' : '−'}${fmt(Math.abs(j.after - j.before))}` : '',
  });
  const ends = new Dots({ capacity: 2, size: 16, color: c });
  ends.setPoints([0, 0, 0, 1, 1, 0]);
  sPlot.panel.add(ends);
  const pins = (): { startVelocity?: number; endVelocity?: number } => ({
    startVelocity: ctx.params.pin0 ? 0 : undefined,
    endVelocity: ctx.params.pin1 ? 0 : undefined,
  });
  let profile: MonotoneSpeedCurve = monotoneSpeedCurve(sanitizeSpeedPoints(ctx.params.pts), pins());
  sPlot.fn('s', c, quantity(profile, 's'));
  vPlot.fn('v', c, quantity(profile, 'v'), 400);

  para(side, txt.note, 'ease-note');
  const presetRow = el('label', 'control designer-preset', side);
  el('span', '', presetRow, txt.preset);
  const presetBox = el('select', '', presetRow);
  el('option', '', presetBox, 'choose…').value = '';
  for (const p of PRESETS)
    el(
      'option',
      '',
      presetBox,
      txt.presetOption(
        (txt.presetNames as Record<string, string>)[p.name] ?? p.name,
        (txt.presets as Record<string, string>)[p.name] ?? p.note,
      ),
    ).value = p.name;
  presetBox.addEventListener('change', () => {
    const p = PRESETS.find((q) => q.name === presetBox.value);
    if (!p) return;
    // Seven points follow a preset closely; its ends tell whether v is pinned to 0 there.
    ctx.set(
      { pts: sanitizeSpeedPoints(presetPoints(p.profile, 7)), pin0: p.startsAtRest, pin1: p.endsAtRest },
      { commit: true },
    );
    presetBox.value = '';
  });
  const pinRow = el('div', 'ease-buttons', side);
  toggle(pinRow, ctx, 'pin0', txt.startsAtRest);
  toggle(pinRow, ctx, 'pin1', txt.stopsAtRest);
  toggle(pinRow, ctx, 'race', txt.race);
  const buttons = el('div', 'ease-buttons', side);
  // Handles and buttons work on the cleaned list, whatever order the URL gave.
  const cur = (): number[][] => sanitizeSpeedPoints(ctx.params.pts);
  const del = (i: number): void => ctx.set({ pts: cur().filter((_, j) => j !== i) }, { commit: true });
  const addBtn = button(buttons, txt.addPoint, () =>
    ctx.set({ pts: addSpeedPoint(cur()) }, { commit: true }),
  );
  const delBtn = button(buttons, txt.deleteLast, () => del(cur().length - 1));
  button(buttons, txt.download, () => {
    const url = URL.createObjectURL(new Blob([json.value], { type: 'application/json' }));
    const a = el('a', '', document.body);
    a.href = url;
    a.download = 'speed-curve.json';
    a.click();
    a.remove();
    setTimeout(() => URL.revokeObjectURL(url), 1000);
  });
  const jsonLabel = el('label', 'ease-json-label', side, txt.jsonLabel);
  const json = el('textarea', 'ease-json', side);
  json.readOnly = true;
  json.id = `speed-json-${Math.random().toString(36).slice(2, 8)}`;
  jsonLabel.htmlFor = json.id;
  const peaks = readout(side, txt.peaks);
  const kinks = el('p', 'ease-note', side);
  const race = readout(side, txt.raceOut);

  let handles: Handle[] = [];
  const makeHandles = (n: number): void => {
    handles.forEach((h) => h.dispose());
    handles = Array.from({ length: n }, (_, i) => {
      return new Handle(sPlot.panel, {
        label: txt.point(i + 1),
        get: () => cur()[i] ?? [0.5, 0.5],
        min: [0, 0],
        max: [1, 1],
        step: 0.01,
        color: c,
        tag: false,
        // Stay between the neighbours: t strictly increasing, s never decreasing.
        constrain: (p) => {
          const all = [[0, 0], ...cur(), [1, 1]];
          const a = all[i]!;
          const b = all[i + 2]!;
          return [
            Math.min(b[0]! - GAP, Math.max(a[0]! + GAP, p[0]!)),
            Math.min(b[1]!, Math.max(a[1]!, p[1]!)),
          ];
        },
        describe: (p) => txt.pointAt(i + 1, fmt(p[0]!), fmt(p[1]!)),
        onMove: (p, phase) =>
          ctx.set({ pts: cur().map((q, j) => (j === i ? p : q)) }, { commit: phase === 'end' }),
        onDelete: () => del(i),
      });
    });
  };

  const draw = (t: number): void => {
    runner.draw(t);
    sPlot.cursor(t);
    vPlot.cursor(t);
    accel.plot.cursor(t);
    if (ctx.params.race) {
      const mine = profile.distance(t);
      race.set(txt.raceValue(fmt(t), fmt(mine), fmt(sineEase.distance(t)), fmt(PARABOLIC.distance(t))));
    }
  };
  const update = (): void => {
    const pts = sanitizeSpeedPoints(ctx.params.pts);
    if (handles.length !== pts.length) makeHandles(pts.length);
    handles.forEach((h) => h.refresh());
    profile = monotoneSpeedCurve(pts, pins());
    sPlot.setFn('s', quantity(profile, 's'));
    vPlot.setRange({ y: [0, niceCeil(Math.max(1.2, 1.15 * profile.peakVelocity))] });
    vPlot.setFn('v', quantity(profile, 'v'));
    largest = profile.kinks.reduce(
      (best, k) =>
        Math.abs(k.after - k.before) > best.size ? { t: k.t, size: Math.abs(k.after - k.before) } : best,
      { t: -1, size: 0 },
    ).t;
    const jumps = accel.set('a', c, profile);
    runner.setProfile(2, profile, 20);
    runner.setVisible(0, ctx.params.race);
    runner.setVisible(1, ctx.params.race);
    for (const tag of tags.slice(0, 2)) tag.hidden = !ctx.params.race;
    race.el.hidden = !ctx.params.race;
    const n = profile.kinks.length;
    kinks.textContent = n
      ? txt.kinks(pts.length, n, fmt(Math.max(...profile.kinks.map((k) => Math.abs(k.after - k.before)))))
      : txt.noKinks;
    accel.plot.panel.describe(txt.describeAccel(jumps.length, n, fmt(profile.peakAcceleration, 1)));
    json.value = speedCurveJson(pts);
    addBtn.disabled = pts.length >= MAX_POINTS;
    delBtn.disabled = pts.length === 0;
    peaks.set(
      txt.peaksValue(
        fmt(profile.peakVelocity),
        fmt(profile.peakAcceleration, 1),
        fmt(profile.velocity(0)),
        fmt(profile.velocity(1)),
      ),
    );
    const list = pts.map((p) => `(${fmt(p[0]!)}, ${fmt(p[1]!)})`).join(', ');
    sPlot.panel.describe(
      txt.describe(pts.length ? list : '', fmt(profile.peakVelocity), profile.velocity(0) < 0.05),
    );
    draw(clock.t);
  };
  runner.scrub(clock, txt.scrubNames);
  for (const p of [sPlot, vPlot, accel.plot]) scrubPlot(p, clock);
  clock.onTick(draw);
  copyAs(side, () => easingItems(profile));
  ctx.onParams(update);
  update();
}
