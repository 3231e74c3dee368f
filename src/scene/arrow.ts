import { Polyline, type PolylineOptions } from './polyline';

/**
 * A vector drawn as a thick arrow, updated in place: tangents P′(0), P′(1) and weighted vectors.
 * The shaft is this polyline (2 points) and the head a child polyline (barb, tip, barb): in one
 * strip the hairpin at the tip made the miter join collapse the shaft to a hairline.
 * A zero-length vector draws nothing.
 */
export class Arrow extends Polyline {
  private readonly buf = new Float32Array(15);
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
    const c = Math.cos(0.45);
    const s = Math.sin(0.45);
    const pts = [
      ax, ay,
      bx, by,
      bx - h * (ux * c - uy * s), by - h * (uy * c + ux * s),
      bx, by,
      bx - h * (ux * c + uy * s), by - h * (uy * c - ux * s),
    ];
    for (let i = 0; i < 5; i++) {
      this.buf[3 * i] = pts[2 * i]!;
      this.buf[3 * i + 1] = pts[2 * i + 1]!;
      this.buf[3 * i + 2] = 0;
    }
    this.setPoints(this.buf, 2);
    // head: barb, tip, barb (points 2, 1, 4 of the list above)
    this.headBuf.set(this.buf.subarray(6, 9), 0);
    this.headBuf.set(this.buf.subarray(3, 6), 3);
    this.headBuf.set(this.buf.subarray(12, 15), 6);
    this.head.setPoints(this.headBuf, 3);
  }

  override dispose(): void {
    this.head.dispose();
    super.dispose();
  }
}
