/**
 * Scrubbing by the object (issue 17, "scrub anything"): a pointer dropped near a moving object's path
 * gives the time t whose position is nearest to it, and a plot's x gives t through a monotone map.
 * t ↦ position is not one-to-one where the object rests or moves very slowly (an ease's ends, a rest
 * before 0), nor where a path comes back near itself: there the t nearest the current one wins, so a
 * drag never jumps along the timeline to a far moment that happens to sit at the same place.
 */

/** Options of nearestT. */
export interface NearestTOptions {
  /** The range of t searched. Default [0, 1]. */
  readonly range?: readonly [number, number];
  /** Samples of t across the range (chords between them are projected onto). Default 400. */
  readonly samples?: number;
  /** The current t: among near-ties (within `tie` of the best distance) the closest to it wins. */
  readonly near?: number;
  /** Visits this close to the best distance count as a tie. Default 0.3 % of the path's extent. */
  readonly tie?: number;
}

/** The motion's position at t, written into out[0], out[1] (a 2-D position; z is ignored). */
export type PositionInto = (t: number, out: Float64Array) => void;

/**
 * The t in `range` whose position (by `at`) is nearest to `target` (x, y): the motion is sampled at
 * `samples` equal steps of t, the target projected onto each chord between neighbours, and t read
 * proportionally along the chord. Exact at the samples and for motion at constant velocity; elsewhere
 * within the chord's sagitta of the true nearest point. Non-finite targets give `near` (or the start).
 */
export function nearestT(at: PositionInto, target: readonly number[], options: NearestTOptions = {}): number {
  const [t0, t1] = options.range ?? [0, 1];
  if (!(Number.isFinite(t0) && Number.isFinite(t1) && t1 >= t0)) {
    throw new RangeError(
      `nearestT: options.range must be finite with range[0] ≤ range[1], got [${t0}, ${t1}]`,
    );
  }
  const samples = Math.max(1, Math.floor(options.samples ?? 400));
  const near =
    options.near !== undefined && Number.isFinite(options.near)
      ? Math.min(t1, Math.max(t0, options.near))
      : t0;
  const tx = target[0]!;
  const ty = target[1]!;
  if (!Number.isFinite(tx) || !Number.isFinite(ty)) return near;
  const xs = new Float64Array(samples + 1);
  const ys = new Float64Array(samples + 1);
  const p = new Float64Array(3);
  let minX = Infinity;
  let maxX = -Infinity;
  let minY = Infinity;
  let maxY = -Infinity;
  for (let i = 0; i <= samples; i++) {
    at(t0 + ((t1 - t0) * i) / samples, p);
    xs[i] = p[0]!;
    ys[i] = p[1]!;
    minX = Math.min(minX, p[0]!);
    maxX = Math.max(maxX, p[0]!);
    minY = Math.min(minY, p[1]!);
    maxY = Math.max(maxY, p[1]!);
  }
  const tie = options.tie ?? 0.003 * Math.hypot(maxX - minX, maxY - minY);
  // Each chord's nearest point to the target, as (distance, t).
  const ds = new Float64Array(samples + 1);
  const ts = new Float64Array(samples + 1);
  let best = Infinity;
  for (let i = 0; i < samples; i++) {
    const ax = xs[i]!;
    const ay = ys[i]!;
    const ex = xs[i + 1]! - ax;
    const ey = ys[i + 1]! - ay;
    const ee = ex * ex + ey * ey;
    const f = ee > 0 ? Math.min(1, Math.max(0, ((tx - ax) * ex + (ty - ay) * ey) / ee)) : 0;
    const d = Math.hypot(ax + f * ex - tx, ay + f * ey - ty);
    ds[i] = d;
    ts[i] = t0 + ((t1 - t0) * (i + f)) / samples;
    best = Math.min(best, d);
  }
  if (samples === 0 || best === Infinity) return near;
  // Each visit of the path near the target is a local minimum of the chords' distances (a plateau
  // where the object rests: every chord of it is as near). Among the visits within `tie` of the best,
  // the one closest to `near` wins; on a chord of zero length, the t of it closest to `near`.
  let pick = near;
  let gap = Infinity;
  for (let i = 0; i < samples; i++) {
    const d = ds[i]!;
    if (!(d <= best + tie) || (i > 0 && ds[i - 1]! < d) || (i < samples - 1 && ds[i + 1]! < d)) continue;
    const lo = t0 + ((t1 - t0) * i) / samples;
    const hi = t0 + ((t1 - t0) * (i + 1)) / samples;
    const still = xs[i] === xs[i + 1] && ys[i] === ys[i + 1];
    const t = still ? Math.min(hi, Math.max(lo, near)) : ts[i]!;
    const g = Math.abs(t - near) + (d - best) * 1e-9; // equal gaps broken towards the nearer visit
    if (g < gap) {
      gap = g;
      pick = t;
    }
  }
  return pick;
}

/**
 * The x in [lo, hi] with g(x) = y for a non-decreasing g (bisection to the last bit): a plot's value
 * back to its x, e.g. t from s/L on the arc-length pipeline. y at or below g(lo) gives lo, at or above g(hi)
 * gives hi (the ends exact); on a flat stretch inside, the left end of the level set.
 */
export function invertMonotone(g: (x: number) => number, y: number, lo = 0, hi = 1): number {
  if (!(Number.isFinite(lo) && Number.isFinite(hi) && hi >= lo)) {
    throw new RangeError(`invertMonotone: lo and hi must be finite with lo ≤ hi, got [${lo}, ${hi}]`);
  }
  if (!Number.isFinite(y) || y <= g(lo)) return lo;
  if (y >= g(hi)) return hi;
  let a = lo;
  let b = hi;
  for (let k = 0; k < 200 && b - a > 0; k++) {
    const m = a + (b - a) / 2;
    if (m <= a || m >= b) break;
    if (g(m) < y) a = m;
    else b = m;
  }
  return b;
}
