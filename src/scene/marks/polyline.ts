import { BufferAttribute, BufferGeometry, Color, DoubleSide, Mesh, ShaderMaterial } from 'three';
import { uploadFirst, type UpdateRange } from './upload';
import { viewportUniforms } from '../panel/viewport';

/**
 * A thick line drawn as a triangle ribbon, widened in screen space by the vertex shader and
 * smoothed at its edges in the fragment shader. WebGL lines are 1 px; Line2 costs 6x the frame
 * time in software GL (docs/budgets.md); MSAA doubles it. Capacity is fixed at construction and the
 * buffers are rewritten in place, so a drag allocates nothing.
 */
const vertexShader = /* glsl */ `
uniform vec2 resolution;
uniform float pixelRatio;
uniform float width; // CSS px
attribute vec3 previous;
attribute vec3 next;
attribute float side;
varying float vDist;
varying float vHalf;
vec2 toScreen(vec4 clip) { return clip.xy / clip.w * resolution * 0.5; }
void main() {
  mat4 pvm = projectionMatrix * modelViewMatrix;
  vec4 c = pvm * vec4(position, 1.0);
  vec2 cs = toScreen(c);
  vec2 d1 = cs - toScreen(pvm * vec4(previous, 1.0));
  vec2 d2 = toScreen(pvm * vec4(next, 1.0)) - cs;
  if (dot(d1, d1) < 1e-8) d1 = d2;
  if (dot(d2, d2) < 1e-8) d2 = d1;
  if (dot(d1, d1) < 1e-8) { d1 = vec2(1.0, 0.0); d2 = d1; }
  d1 = normalize(d1);
  d2 = normalize(d2);
  vec2 t = d1 + d2;
  t = dot(t, t) < 1e-6 ? d1 : normalize(t);
  vec2 n = vec2(-t.y, t.x);
  // Miter join, limited so that a hairpin does not shoot a spike across the panel.
  float m = 1.0 / max(dot(n, vec2(-d1.y, d1.x)), 0.5);
  vHalf = width * pixelRatio * 0.5;
  float h = (vHalf + 1.0) * m; // one extra pixel of fringe for the smooth edge
  vDist = side * h;
  c.xy += n * side * h / (resolution * 0.5) * c.w;
  gl_Position = c;
}`;

const fragmentShader = /* glsl */ `
uniform vec3 color;
uniform float opacity;
varying float vDist;
varying float vHalf;
void main() {
  float a = clamp(vHalf + 0.5 - abs(vDist), 0.0, 1.0);
  if (a <= 0.0) discard;
  gl_FragColor = vec4(color, opacity * a);
  #include <colorspace_fragment> // uniforms hold linear colours (three converts on set): back to sRGB
}`;

/** The attributes setPoints rewrites. */
const RIBBON_ATTRIBUTES = ['position', 'previous', 'next'] as const;

export interface PolylineOptions {
  /** Most points the line will ever hold. */
  capacity: number;
  /** CSS pixels; the lecture hall needs at least 3. */
  width?: number;
  color?: string | number;
  opacity?: number;
  /** Draw over everything else in the panel (for 2-D overlays such as cursors). */
  onTop?: boolean;
}

export class Polyline extends Mesh<BufferGeometry, ShaderMaterial> {
  readonly capacity: number;
  private readonly pos: Float32Array;
  private readonly prev: Float32Array;
  private readonly nxt: Float32Array;
  /** Points currently drawn. */
  pointCount = 0;
  /** The upload ranges of position, previous and next, reused by every setPoints. */
  private readonly ranges: UpdateRange[] = RIBBON_ATTRIBUTES.map(() => ({ start: 0, count: 0 }));

  constructor(opts: PolylineOptions) {
    const cap = Math.max(2, Math.floor(opts.capacity));
    const geometry = new BufferGeometry();
    const pos = new Float32Array(cap * 2 * 3);
    const prev = new Float32Array(cap * 2 * 3);
    const nxt = new Float32Array(cap * 2 * 3);
    const side = new Float32Array(cap * 2);
    for (let i = 0; i < cap; i++) {
      side[2 * i] = -1;
      side[2 * i + 1] = 1;
    }
    const index = new Uint32Array((cap - 1) * 6);
    for (let i = 0; i < cap - 1; i++) {
      const a = 2 * i;
      index.set([a, a + 1, a + 2, a + 1, a + 3, a + 2], i * 6);
    }
    geometry.setAttribute('position', new BufferAttribute(pos, 3));
    geometry.setAttribute('previous', new BufferAttribute(prev, 3));
    geometry.setAttribute('next', new BufferAttribute(nxt, 3));
    geometry.setAttribute('side', new BufferAttribute(side, 1));
    geometry.setIndex(new BufferAttribute(index, 1));
    geometry.setDrawRange(0, 0);
    const material = new ShaderMaterial({
      vertexShader,
      fragmentShader,
      transparent: true,
      depthWrite: false,
      depthTest: !opts.onTop,
      side: DoubleSide, // the ribbon's winding flips with the direction of each turn
      uniforms: {
        ...viewportUniforms,
        width: { value: opts.width ?? 4 },
        color: { value: new Color(opts.color ?? 0x000000) },
        opacity: { value: opts.opacity ?? 1 },
      },
    });
    super(geometry, material);
    this.frustumCulled = false;
    this.capacity = cap;
    this.pos = pos;
    this.prev = prev;
    this.nxt = nxt;
    if (opts.onTop) this.renderOrder = 10;
  }

  /** Set the width in CSS pixels. */
  setWidth(px: number): void {
    this.material.uniforms.width!.value = Math.max(0.5, px);
  }

  setColor(c: string | number): void {
    (this.material.uniforms.color!.value as Color).set(c);
  }

  setOpacity(o: number): void {
    this.material.uniforms.opacity!.value = o;
  }

  /**
   * Replace the points from a flat xyz array (`n` points, stride 3). Extra points beyond the
   * capacity are dropped; non-finite coordinates become 0 so that nothing NaN reaches the GPU.
   */
  setPoints(xyz: ArrayLike<number>, n = Math.floor(xyz.length / 3)): void {
    const count = Math.min(n, this.capacity);
    const { pos, prev, nxt } = this;
    for (let i = 0; i < count; i++) {
      for (let k = 0; k < 3; k++) {
        const v = xyz[3 * i + k] ?? 0;
        const f = Number.isFinite(v) ? v : 0;
        pos[6 * i + k] = f;
        pos[6 * i + 3 + k] = f;
      }
    }
    for (let i = 0; i < count; i++) {
      const p = Math.max(0, i - 1);
      const q = Math.min(count - 1, i + 1);
      for (let k = 0; k < 3; k++) {
        prev[6 * i + k] = prev[6 * i + 3 + k] = pos[6 * p + k]!;
        nxt[6 * i + k] = nxt[6 * i + 3 + k] = pos[6 * q + k]!;
      }
    }
    this.pointCount = count;
    const g = this.geometry;
    for (let a = 0; a < RIBBON_ATTRIBUTES.length; a++) {
      uploadFirst(g.getAttribute(RIBBON_ATTRIBUTES[a]!) as BufferAttribute, this.ranges[a]!, count * 6);
    }
    g.setDrawRange(0, count >= 2 ? (count - 1) * 6 : 0);
  }

  /** Convenience for 2-D: points as [x, y] pairs. */
  setPoints2(points: readonly (readonly number[])[]): void {
    const n = Math.min(points.length, this.capacity);
    const tmp = scratch(n * 3);
    for (let i = 0; i < n; i++) {
      const p = points[i]!;
      tmp[3 * i] = p[0] ?? 0;
      tmp[3 * i + 1] = p[1] ?? 0;
      tmp[3 * i + 2] = p[2] ?? 0;
    }
    this.setPoints(tmp, n);
  }

  override dispose(): void {
    this.geometry.dispose();
    this.material.dispose();
  }
}

let scratchBuf = new Float32Array(3 * 1024);
/** One growing scratch buffer shared by the setPoints2 calls (single-threaded, never retained). */
function scratch(n: number): Float32Array {
  if (scratchBuf.length < n) scratchBuf = new Float32Array(Math.max(n, scratchBuf.length * 2));
  return scratchBuf;
}
