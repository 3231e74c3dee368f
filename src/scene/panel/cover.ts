import type { Box } from '../render/renderer';

/**
 * The canvas box for a slide: the whole-pixel rectangle around its panels' boxes, clipped to the
 * window; null when no panel is on screen. `skip(i)` leaves box i out (a flat panel draws itself);
 * `out`, when given, receives the box (and is returned), so that a frame allocates nothing.
 */
export function coverOf(
  rects: readonly Box[],
  winWidth: number,
  winHeight: number,
  skip?: (index: number) => boolean,
  out?: Box,
): Box | null {
  let l = Infinity;
  let t = Infinity;
  let r = -Infinity;
  let b = -Infinity;
  for (let i = 0; i < rects.length; i++) {
    const q = rects[i]!;
    if (skip?.(i) || !(q.width >= 1 && q.height >= 1)) continue;
    l = Math.min(l, q.left);
    t = Math.min(t, q.top);
    r = Math.max(r, q.left + q.width);
    b = Math.max(b, q.top + q.height);
  }
  l = Math.max(0, Math.floor(l));
  t = Math.max(0, Math.floor(t));
  r = Math.min(Math.ceil(winWidth), Math.ceil(r));
  b = Math.min(Math.ceil(winHeight), Math.ceil(b));
  if (!(r - l >= 1 && b - t >= 1)) return null;
  const box = out ?? { left: 0, top: 0, width: 0, height: 0 };
  box.left = l;
  box.top = t;
  box.width = r - l;
  box.height = b - t;
  return box;
}
