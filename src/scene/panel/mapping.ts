/**
 * The arithmetic between a 2-D panel's world rectangle and its box on screen, kept free of DOM
 * and three.js so that it can be tested exactly: fitting the bounds to the box's aspect, and the
 * world ↔ box ↔ client conversions that picking relies on under reveal's CSS scale.
 */
export interface Bounds2 {
  x: readonly [number, number];
  y: readonly [number, number];
}

/** Rectangle of the box on screen, as getBoundingClientRect gives it (already scaled). */
export interface ClientRect {
  left: number;
  top: number;
  width: number;
  height: number;
}

/**
 * The world rectangle to show in a box of w × h layout pixels: 'equal' grows the bounds
 * symmetrically so that one unit is as long across as up (circles stay round); 'stretch' keeps them.
 * Degenerate bounds or boxes still give a finite, non-empty rectangle.
 */
export function fitBounds(b: Bounds2, w: number, h: number, aspect: 'equal' | 'stretch'): Bounds2 {
  let [x0, x1] = b.x;
  let [y0, y1] = b.y;
  if (!(x1 - x0 > 0)) [x0, x1] = [x0 - 0.5, x0 + 0.5];
  if (!(y1 - y0 > 0)) [y0, y1] = [y0 - 0.5, y0 + 0.5];
  const bw = Math.max(1, w);
  const bh = Math.max(1, h);
  if (aspect === 'equal') {
    const sw = x1 - x0;
    const sh = y1 - y0;
    if (sw / sh < bw / bh) {
      const grow = (sh * (bw / bh) - sw) / 2;
      x0 -= grow;
      x1 += grow;
    } else {
      const grow = (sw * (bh / bw) - sh) / 2;
      y0 -= grow;
      y1 += grow;
    }
  }
  return { x: [x0, x1], y: [y0, y1] };
}

/** World point → fractions of the box (0 at the left, 0 at the top). */
export function worldToBox(shown: Bounds2, p: readonly number[]): [number, number] {
  const out: [number, number] = [0, 0];
  return worldToBoxInto(shown, p[0] ?? 0, p[1] ?? 0, out);
}

/** worldToBox of the point (px, py) written into `out` (fx, fy), for drawing every frame. */
export function worldToBoxInto<T extends { [i: number]: number }>(
  shown: Bounds2,
  px: number,
  py: number,
  out: T,
): T {
  const { x, y } = shown;
  out[0] = (px - x[0]) / (x[1] - x[0]);
  out[1] = (y[1] - py) / (y[1] - y[0]);
  return out;
}

/** Pointer position → world point: the exact inverse of worldToBox composed with the box's rect. */
export function clientToWorld(
  shown: Bounds2,
  rect: ClientRect,
  clientX: number,
  clientY: number,
): [number, number] {
  const fx = (clientX - rect.left) / Math.max(1e-9, rect.width);
  const fy = (clientY - rect.top) / Math.max(1e-9, rect.height);
  const { x, y } = shown;
  return [x[0] + fx * (x[1] - x[0]), y[1] - fy * (y[1] - y[0])];
}

/**
 * Width over height a panel keeps when the column gives it only a width: a round 2-D view its
 * world rectangle's (within 3:4 to 2:1, so a tall or flat range still leaves a usable box), a 3-D
 * view 4:3, a plot (stretched to its box) 16:10.
 */
export function naturalAspect(kind: '2d' | '3d', aspect: 'equal' | 'stretch', b: Bounds2): number {
  if (kind === '3d') return 4 / 3;
  if (aspect === 'stretch') return 16 / 10;
  const w = b.x[1] - b.x[0];
  const h = b.y[1] - b.y[0];
  if (!(w > 0) || !(h > 0)) return 16 / 10;
  return Math.min(2, Math.max(0.75, w / h));
}
