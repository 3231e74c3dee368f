import { BufferAttribute, BufferGeometry, Color, DoubleSide, Mesh, ShaderMaterial } from 'three';
import { uploadFirst, type UpdateRange } from './upload';
import { viewportUniforms } from '../panel/viewport';

/**
 * Short marks drawn across a curve (equal-u ticks), each a screen-space rectangle of fixed CSS-pixel
 * length and width, so a tick reads the same at any zoom. One mesh for all marks: a draw call, not
 * one per tick. Input per mark: a point and a second point along the curve's direction there.
 */
const vertexShader = /* glsl */ `
uniform vec2 resolution;
uniform float pixelRatio;
uniform float width;  // across the mark's stroke, CSS px
uniform float length; // across the curve, CSS px
attribute vec3 toward;
attribute vec2 corner;
vec2 toScreen(vec4 clip) { return clip.xy / clip.w * resolution * 0.5; }
void main() {
  mat4 pvm = projectionMatrix * modelViewMatrix;
  vec4 c = pvm * vec4(position, 1.0);
  vec2 d = toScreen(pvm * vec4(toward, 1.0)) - toScreen(c);
  d = dot(d, d) < 1e-12 ? vec2(1.0, 0.0) : normalize(d);
  vec2 n = vec2(-d.y, d.x);
  vec2 off = (n * corner.x * length * 0.5 + d * corner.y * width * 0.5) * pixelRatio;
  c.xy += off / (resolution * 0.5) * c.w;
  gl_Position = c;
}`;

const fragmentShader = /* glsl */ `
uniform vec3 color;
uniform float opacity;
void main() {
  gl_FragColor = vec4(color, opacity);
  #include <colorspace_fragment>
}`;

const CORNERS = [-1, -1, 1, -1, 1, 1, -1, 1];

export interface CrossMarksOptions {
  capacity: number;
  /** Across the curve, CSS px (default 22). */
  length?: number;
  /** Stroke width, CSS px (default 4). */
  width?: number;
  color?: string | number;
  opacity?: number;
}

export class CrossMarks extends Mesh<BufferGeometry, ShaderMaterial> {
  readonly capacity: number;
  private readonly pos: Float32Array;
  private readonly tow: Float32Array;
  private readonly ranges: UpdateRange[] = [
    { start: 0, count: 0 },
    { start: 0, count: 0 },
  ];

  constructor(opts: CrossMarksOptions) {
    const cap = Math.max(1, Math.floor(opts.capacity));
    const g = new BufferGeometry();
    const pos = new Float32Array(cap * 4 * 3);
    const tow = new Float32Array(cap * 4 * 3);
    const corner = new Float32Array(cap * 8);
    const index = new Uint32Array(cap * 6);
    for (let i = 0; i < cap; i++) {
      corner.set(CORNERS, 8 * i);
      const a = 4 * i;
      index.set([a, a + 1, a + 2, a, a + 2, a + 3], 6 * i);
    }
    g.setAttribute('position', new BufferAttribute(pos, 3));
    g.setAttribute('toward', new BufferAttribute(tow, 3));
    g.setAttribute('corner', new BufferAttribute(corner, 2));
    g.setIndex(new BufferAttribute(index, 1));
    g.setDrawRange(0, 0);
    const material = new ShaderMaterial({
      vertexShader,
      fragmentShader,
      transparent: true,
      depthWrite: false,
      side: DoubleSide,
      uniforms: {
        ...viewportUniforms,
        width: { value: opts.width ?? 4 },
        length: { value: opts.length ?? 22 },
        color: { value: new Color(opts.color ?? 0x000000) },
        opacity: { value: opts.opacity ?? 1 },
      },
    });
    super(g, material);
    this.frustumCulled = false;
    this.capacity = cap;
    this.pos = pos;
    this.tow = tow;
  }

  setColor(c: string | number): void {
    (this.material.uniforms.color!.value as Color).set(c);
  }

  /**
   * Marks from `pairs` (stride numbers per point, two points per mark: where, and a point along the
   * curve from there), `n` marks. Non-finite coordinates become 0.
   */
  setMarks(pairs: ArrayLike<number>, n: number, stride = 3): void {
    const count = Math.min(n, this.capacity);
    for (let i = 0; i < count; i++) {
      for (let k = 0; k < 3; k++) {
        const a = k < stride ? (pairs[2 * i * stride + k] ?? 0) : 0;
        const b = k < stride ? (pairs[(2 * i + 1) * stride + k] ?? 0) : 0;
        const fa = Number.isFinite(a) ? a : 0;
        const fb = Number.isFinite(b) ? b : 0;
        for (let v = 0; v < 4; v++) {
          this.pos[12 * i + 3 * v + k] = fa;
          this.tow[12 * i + 3 * v + k] = fb;
        }
      }
    }
    const g = this.geometry;
    uploadFirst(g.getAttribute('position') as BufferAttribute, this.ranges[0]!, count * 12);
    uploadFirst(g.getAttribute('toward') as BufferAttribute, this.ranges[1]!, count * 12);
    g.setDrawRange(0, count * 6);
  }

  override dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
  }
}
