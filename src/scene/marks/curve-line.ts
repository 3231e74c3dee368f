import { sampleInto, type Curve } from '../../math';
import { Polyline, type PolylineOptions } from './polyline';

/** A curve of the math layer drawn as a thick line, resampled in place whenever the curve changes. */
export class CurveLine extends Polyline {
  private readonly buf: Float32Array;
  /** One point of the curve (setCurveRange), kept: a highlighted piece is redrawn every frame. */
  private point = new Float64Array(3);

  constructor(
    private readonly samples: number,
    opts: Omit<PolylineOptions, 'capacity'>,
  ) {
    super({ ...opts, capacity: samples + 1 });
    this.buf = new Float32Array((samples + 1) * 3);
  }

  setCurve(curve: Curve | null): void {
    if (!curve) return this.setPoints(this.buf, 0);
    sampleInto(curve, this.samples, this.buf, 3);
    this.setPoints(this.buf, this.samples + 1);
  }

  /** Draw only the part of the curve with u in [u0, u1] (a highlighted segment). */
  setCurveRange(curve: Curve, u0: number, u1: number): void {
    const n = this.samples;
    const d = curve.dimension;
    if (this.point.length < d) this.point = new Float64Array(d);
    const tmp = this.point;
    for (let i = 0; i <= n; i++) {
      curve.atInto(u0 + ((u1 - u0) * i) / n, tmp);
      this.buf[3 * i] = tmp[0] ?? 0;
      this.buf[3 * i + 1] = d > 1 ? tmp[1]! : 0;
      this.buf[3 * i + 2] = d > 2 ? tmp[2]! : 0;
    }
    this.setPoints(this.buf, n + 1);
  }
}
