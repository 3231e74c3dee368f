import { messages } from '../../i18n';

/** The kit's own words (controls, handles, plots, exercises, predictions), English the source. */
export default messages('slides/kit/text', {
  clock: {
    play: '▶ Play',
    pause: '❚❚ Pause',
    playAria: 'Play (K)',
    pauseAria: 'Pause (K)',
    loop: 'loop',
    speed: 'playback speed',
  },
  /** A moving object as a slider of the clock. */
  scrubObject: 'moving object: drag along the path to set t',
  /** One of several named objects (sine, parabolic) as a slider of the clock. */
  scrubNamedObject: (name: string) => `${name} object: drag along the path to set t`,
  scrubCursor: (plot: string) => `cursor of ${plot}: drag to set t`,
  thePlot: 'the plot',
  key: (n: number) => `key ${n}`,
  keyCopy: (n: number, copy: number) => `key ${n} (copy ${copy})`,
  knotAt: (name: string, t: string) => `${name} at t = ${t}`,
  accel: {
    caption: 'a(t): steps where the acceleration jumps',
    vJumps: 'v jumps',
  },
  quantity: {
    s: 'distance s(t)',
    v: 'velocity v(t) = ds/dt',
    a: 'acceleration a(t) = dv/dt',
  },
  table: {
    caption: 'Arc length table',
    arcLength: 'Arc length',
  },
  avars: {
    legend: 'Avars',
    rootX: 'root x',
    rootY: 'root y',
    shoulder: 'shoulder θ1',
    elbow: 'elbow θ2',
    wrist: 'wrist θ3',
    editKey: 'Edit key',
    pick: (n: number) => `Key ${n}`,
  },
  equalU: 'Ticks at u = 0, 0.1, …, 1 (close = slow)',
  tangentNote: 'arrows drawn at ⅓ of P′',
  matrixEntries: 'matrix entries: focus one to see the term it multiplies',
  product: {
    back: '◀ entry',
    next: 'entry ▶',
    all: 'all',
    clear: 'clear',
    backAria: (what: string) => `previous entry of ${what}`,
    nextAria: (what: string) => `next entry of ${what}`,
    allAria: (what: string) => `all of ${what}`,
    clearAria: (what: string) => `clear ${what}`,
    where: (k: number) => `${k} of 16 entries`,
    /** TeX text, before the first entry is built. */
    eachEntry: 'each entry: a row times a column',
  },
  predict: {
    region: 'Predict, then reveal',
    reveal: 'Reveal the answer',
  },
  exercise: {
    title: (title: string) => `Exercise: ${title}`,
    jump: (title: string) => `Exercise: ${title} ↓`,
    check: 'Check',
    solve: 'Show solution',
    hint: (hint: string) => `Hint: ${hint}`,
    right: 'Right.',
    notYet: 'Not yet.',
    solution: 'Solution:',
    checked: (n: number) => (n === 1 ? 'Checked 1 time.' : `Checked ${n} times.`),
  },
  copyAs: {
    title: 'Copy as …',
    textAria: 'Text to copy',
    noClipboard: 'The clipboard is not available here: the text is selected below, copy it with Ctrl+C.',
    copied: (what: string) => `Copied: ${what}.`,
    /** Which of several profiles or curves an item is ("CSS linear() easing, sine: …", "sine: SVG path d"). */
    of: (name: string) => `, ${name}`,
    pre: (name: string) => `${name}: `,
    goodFit: 'a good fit',
    roughFit: 'a rough fit',
    linear: (of: string, stops: number, error: string) =>
      `CSS linear() easing${of}: ${stops} stops, distance error ≤ ${error}`,
    cubicBezier: (of: string, fit: string, error: string) =>
      `CSS cubic-bezier()${of}: ${fit}, largest distance error ${error}`,
    svg: (pre: string) => `${pre}SVG path d (cubic Béziers, y flipped for SVG)`,
    threeBezier: (pre: string) => `${pre}three.js: CurvePath of CubicBezierCurve3`,
    threeCatmullRom: (pre: string, tension: number) => `${pre}three.js: CatmullRomCurve3, tension ${tension}`,
  },
});
