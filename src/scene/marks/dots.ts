import { BufferAttribute, BufferGeometry, Color, Points, ShaderMaterial } from 'three';
import { uploadFirst, type UpdateRange } from './upload';
import { viewportUniforms } from '../panel/viewport';

/**
 * Round dots of a fixed size in CSS pixels (keys, in-between marks, table samples), drawn as
 * GL points with a smooth disc edge. Fixed capacity, rewritten in place.
 */
const vertexShader = /* glsl */ `
uniform float size;
uniform float pixelRatio;
attribute vec3 color;
varying vec3 vColor;
void main() {
  vColor = color;
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
  gl_PointSize = size * pixelRatio;
}`;

const fragmentShader = /* glsl */ `
uniform float size;
uniform float pixelRatio;
uniform float ring;
uniform float opacity;
varying vec3 vColor;
void main() {
  float px = size * pixelRatio;
  float r = length(gl_PointCoord - 0.5) * px; // distance from centre in device px
  float outer = clamp(px * 0.5 - r, 0.0, 1.0);
  if (outer <= 0.0) discard;
  // ring > 0 draws a hollow marker of that thickness (device px).
  float inner = ring > 0.0 ? clamp(r - (px * 0.5 - ring * pixelRatio), 0.0, 1.0) : 1.0;
  gl_FragColor = vec4(vColor, opacity * outer * inner);
  #include <colorspace_fragment> // linear colours back to sRGB, as the palette means them
}`;

/** The attributes setPoints rewrites. */
const DOT_ATTRIBUTES = ['position', 'color'] as const;

export interface DotsOptions {
  capacity: number;
  /** Diameter in CSS pixels. */
  size?: number;
  color?: string | number;
  /** Hollow ring thickness in CSS px; 0 = filled. */
  ring?: number;
  opacity?: number;
}

export class Dots extends Points<BufferGeometry, ShaderMaterial> {
  readonly capacity: number;
  private readonly pos: Float32Array;
  private readonly col: Float32Array;
  private readonly base = new Color();
  private readonly tmp = new Color();
  /** The upload ranges of position and color, reused by every setPoints. */
  private readonly ranges: UpdateRange[] = DOT_ATTRIBUTES.map(() => ({ start: 0, count: 0 }));

  constructor(opts: DotsOptions) {
    const cap = Math.max(1, Math.floor(opts.capacity));
    const geometry = new BufferGeometry();
    const pos = new Float32Array(cap * 3);
    const col = new Float32Array(cap * 3);
    geometry.setAttribute('position', new BufferAttribute(pos, 3));
    geometry.setAttribute('color', new BufferAttribute(col, 3));
    geometry.setDrawRange(0, 0);
    const material = new ShaderMaterial({
      vertexShader,
      fragmentShader,
      transparent: true,
      depthWrite: false,
      uniforms: {
        ...viewportUniforms,
        size: { value: opts.size ?? 12 },
        ring: { value: opts.ring ?? 0 },
        opacity: { value: opts.opacity ?? 1 },
      },
    });
    super(geometry, material);
    this.frustumCulled = false;
    this.renderOrder = 5;
    this.capacity = cap;
    this.pos = pos;
    this.col = col;
    this.base.set(opts.color ?? 0x000000);
  }

  setSize(px: number): void {
    this.material.uniforms.size!.value = px;
  }

  setColor(c: string | number): void {
    this.base.set(c);
  }

  setOpacity(o: number): void {
    this.material.uniforms.opacity!.value = o;
  }

  /**
   * Replace the dots from a flat xyz array. `colors`, when given, is one colour per dot
   * (CSS string or number); otherwise every dot takes the base colour.
   */
  setPoints(
    xyz: ArrayLike<number>,
    n = Math.floor(xyz.length / 3),
    colors?: readonly (string | number)[],
  ): void {
    const count = Math.min(n, this.capacity);
    for (let i = 0; i < count; i++) {
      for (let k = 0; k < 3; k++) {
        const v = xyz[3 * i + k] ?? 0;
        this.pos[3 * i + k] = Number.isFinite(v) ? v : 0;
      }
      const c = colors?.[i] !== undefined ? this.tmp.set(colors[i]!) : this.base;
      this.col[3 * i] = c.r;
      this.col[3 * i + 1] = c.g;
      this.col[3 * i + 2] = c.b;
    }
    const g = this.geometry;
    for (let a = 0; a < DOT_ATTRIBUTES.length; a++) {
      uploadFirst(g.getAttribute(DOT_ATTRIBUTES[a]!) as BufferAttribute, this.ranges[a]!, count * 3);
    }
    g.setDrawRange(0, count);
  }

  /** Convenience for 2-D: dots at [x, y] pairs. */
  setPoints2(points: readonly (readonly number[])[], colors?: readonly (string | number)[]): void {
    const n = Math.min(points.length, this.capacity);
    if (scratch.length < n * 3) scratch = new Float32Array(n * 3);
    const flat = scratch;
    for (let i = 0; i < n; i++) {
      flat[3 * i] = points[i]![0] ?? 0;
      flat[3 * i + 1] = points[i]![1] ?? 0;
      flat[3 * i + 2] = points[i]![2] ?? 0;
    }
    this.setPoints(flat, n, colors);
  }

  override dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
  }
}

/** One scratch buffer shared by the setPoints2 calls (single-threaded, copied at once, never kept). */
let scratch = new Float32Array(3 * 64);
