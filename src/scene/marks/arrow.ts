import { Polyline, type PolylineOptions } from './polyline';

/**
 * A vector drawn as a thick arrow, updated in place: tangents P′(0), P′(1) and weighted vectors.
 * The shaft is this polyline (2 points) and the head a child polyline (barb, tip, barb): in one
 * strip the hairpin at the tip made the miter join collapse the shaft to a hairline.
 * A zero-length vector draws nothing.
 */
/** Point `i` of a buffer of (x, y, z) triples set to (x, y, 0). */
function at(buf: Float32Array, i: number, x: number, y: number): void {
  buf[3 * i] = x;
  buf[3 * i + 1] = y;
  buf[3 * i + 2] = 0;
}

/** The barbs' half-angle (0.45 rad, about 26°), its cosine and sine computed once. */
const COS = Math.cos(0.45);
const SIN = Math.sin(0.45);

export class Arrow extends Polyline {
  private readonly buf = new Float32Array(6);
  private readonly headBuf = new Float32Array(9);
  private readonly head: Polyline;

  constructor(opts: Omit<PolylineOptions, 'capacity'>) {
    super({ ...opts, capacity: 2 });
    this.head = new Polyline({ ...opts, capacity: 3 });
    this.add(this.head);
  }

  override setColor(c: string | number): void {
    super.setColor(c);
    this.head.setColor(c);
  }

  override setOpacity(o: number): void {
    super.setOpacity(o);
    this.head.setOpacity(o);
  }

  override setWidth(px: number): void {
    super.setWidth(px);
    this.head.setWidth(px);
  }

  /** From `a` to `b` (world units); `head` is the barb length in world units. */
  set(a: readonly number[], b: readonly number[], head: number): void {
    const ax = a[0] ?? 0;
    const ay = a[1] ?? 0;
    const dx = (b[0] ?? 0) - ax;
    const dy = (b[1] ?? 0) - ay;
    const len = Math.hypot(dx, dy);
    if (!(len > 1e-9) || !Number.isFinite(len)) {
      this.head.setPoints(this.buf, 0);
      return this.setPoints(this.buf, 0);
    }
    // Barbs never longer than 40 % of the shaft, so a short vector still reads as an arrow.
    const h = Math.min(head, 0.4 * len);
    const ux = dx / len;
    const uy = dy / len;
    const bx = ax + dx;
    const by = ay + dy;
    // Shaft a → tip, head barb → tip → barb: written straight into the two buffers (this runs every
    // frame on a moving object, so no point list and no subarray views are made).
    const lx = bx - h * (ux * COS - uy * SIN);
    const ly = by - h * (uy * COS + ux * SIN);
    const rx = bx - h * (ux * COS + uy * SIN);
    const ry = by - h * (uy * COS - ux * SIN);
    // written in place: an arrow moves every frame, and a fresh array per frame is garbage
    at(this.buf, 0, ax, ay);
    at(this.buf, 1, bx, by);
    this.setPoints(this.buf, 2);
    at(this.headBuf, 0, lx, ly);
    at(this.headBuf, 1, bx, by);
    at(this.headBuf, 2, rx, ry);
    this.head.setPoints(this.headBuf, 3);
  }

  override dispose(): void {
    this.head.dispose();
    super.dispose();
  }
}
