/**
 * Script work per drawn frame (milliseconds), kept in a fixed ring so that measuring costs no
 * allocation; `npm run perf` reads and clears it through the deck's test window.
 */
const ring = new Float64Array(8192);
let count = 0;

let pending = 0;

/** Work done outside the frame (a pointer event moving a handle) counts towards the next frame. */
export function addWork(ms: number): void {
  pending += ms;
}

export function recordFrameWork(ms: number): void {
  ring[count % ring.length] = ms + pending;
  pending = 0;
  count++;
}

/** The samples since the last call, oldest first (at most the ring's size). */
export function takeFrameWork(): number[] {
  const n = Math.min(count, ring.length);
  const start = count - n;
  const out: number[] = [];
  for (let i = 0; i < n; i++) out.push(ring[(start + i) % ring.length]!);
  count = 0;
  return out;
}

let firstDraw = -1;

/** The time of the first frame any slide drew (performance.now()), for the time-to-first-frame figure. */
export function markDrawn(): void {
  if (firstDraw < 0) firstDraw = performance.now();
}

export function firstDrawAt(): number {
  return firstDraw;
}
