import { Color, Matrix4, Vector3, type Object3D } from 'three';
import { CrossMarks } from '../marks/cross-marks';
import { Dots } from '../marks/dots';
import type { Panel } from '../panel/panel';
import { Polyline } from '../marks/polyline';
import { Silhouettes } from '../marks/silhouette';
import { surface } from '../theme';
import './fallback-2d.css';

/**
 * The panel's lines, dots and objects drawn with Canvas 2D from the same buffers the GPU would
 * read. Without WebGL (switched off by policy, or a driver blacklist) every panel is drawn so, a
 * still picture redrawn when the slide's state changes; with WebGL, only panels that ask for it
 * (PanelOptions.flat).
 */
export function drawFallback(panel: Panel): void {
  let canvas = panel.view.querySelector<HTMLCanvasElement>('canvas.fallback-2d');
  if (!canvas) {
    canvas = document.createElement('canvas');
    canvas.className = 'fallback-2d';
    canvas.setAttribute('aria-hidden', 'true');
    panel.view.prepend(canvas);
  }
  const ratio = Math.min(2, window.devicePixelRatio || 1);
  const { width: w, height: h } = panel.layoutSize();
  if (canvas.width !== Math.round(w * ratio)) canvas.width = Math.round(w * ratio);
  if (canvas.height !== Math.round(h * ratio)) canvas.height = Math.round(h * ratio);
  const g = canvas.getContext('2d');
  if (!g) return;
  g.setTransform(ratio, 0, 0, ratio, 0, 0);
  // Line widths and dot sizes are screen pixels (as the WebGL ribbons draw them); this canvas is
  // laid out in the slide's pixels, which reveal scales: divide by the scale to match.
  const scale = Math.max(0.05, panel.screenRect().width / w);
  g.fillStyle = surface().panel;
  g.fillRect(0, 0, w, h);
  panel.scene.updateMatrixWorld();
  panel.camera.updateMatrixWorld();
  // A flat panel is drawn so every frame of a playing clock: points go through one scratch pair.
  const at = (o: Object3D, x: number, y: number, z: number): Float64Array => {
    panel.toBoxInto(tmp.set(x, y, z).applyMatrix4(o.matrixWorld), xy);
    xy[0] = xy[0]! * w;
    xy[1] = xy[1]! * h;
    return xy;
  };
  panel.scene.traverse((o) => {
    if (!o.visible) return;
    if (o instanceof Polyline) drawLine(g, o, at, scale);
    else if (o instanceof Dots) drawDots(g, o, at, scale);
    else if (o instanceof Silhouettes) drawObjects(g, o, at);
    else if (o instanceof CrossMarks) drawMarks(g, o, at, scale);
  });
}

/** A point of an object → canvas pixels, in a scratch pair that the next call overwrites. */
type At = (o: Object3D, x: number, y: number, z: number) => Float64Array;

/** A linear colour component (three's working space, what the buffers hold) as an sRGB byte. */
function byte(v: number): number {
  const s = v <= 0.0031308 ? 12.92 * v : 1.055 * Math.pow(v, 1 / 2.4) - 0.055;
  return Math.round(Math.min(1, Math.max(0, s)) * 255);
}

function css(c: Color, alpha: number): string {
  return `rgba(${byte(c.r)},${byte(c.g)},${byte(c.b)},${alpha})`;
}

function drawLine(g: CanvasRenderingContext2D, l: Polyline, at: At, scale: number): void {
  const p = l.geometry.getAttribute('position').array as Float32Array;
  if (l.pointCount < 2) return;
  const u = l.material.uniforms;
  g.strokeStyle = css(u.color!.value as Color, u.opacity!.value as number);
  g.lineWidth = (u.width!.value as number) / scale;
  g.lineJoin = 'round';
  g.beginPath();
  for (let i = 0; i < l.pointCount; i++) {
    const q = at(l, p[6 * i]!, p[6 * i + 1]!, p[6 * i + 2]!);
    if (i === 0) g.moveTo(q[0]!, q[1]!);
    else g.lineTo(q[0]!, q[1]!);
  }
  g.stroke();
}

function drawDots(g: CanvasRenderingContext2D, d: Dots, at: At, scale: number): void {
  const p = d.geometry.getAttribute('position').array as Float32Array;
  const c = d.geometry.getAttribute('color').array as Float32Array;
  const r = (d.material.uniforms.size!.value as number) / 2 / scale;
  const n = d.geometry.drawRange.count;
  for (let i = 0; i < n && Number.isFinite(n); i++) {
    const q = at(d, p[3 * i]!, p[3 * i + 1]!, p[3 * i + 2]!);
    const x = q[0]!;
    const y = q[1]!;
    g.fillStyle = `rgb(${byte(c[3 * i]!)},${byte(c[3 * i + 1]!)},${byte(c[3 * i + 2]!)})`;
    g.beginPath();
    g.arc(x, y, r, 0, Math.PI * 2);
    g.fill();
  }
}

/** Equal-u ticks: each mark across the curve, its length and stroke in screen px as the shader draws them. */
function drawMarks(g: CanvasRenderingContext2D, k: CrossMarks, at: At, scale: number): void {
  const p = k.geometry.getAttribute('position').array as Float32Array;
  const t = k.geometry.getAttribute('toward').array as Float32Array;
  const u = k.material.uniforms;
  const half = (u.length!.value as number) / 2 / scale;
  g.strokeStyle = css(u.color!.value as Color, u.opacity!.value as number);
  g.lineWidth = (u.width!.value as number) / scale;
  g.lineCap = 'butt';
  g.beginPath();
  // four vertices per mark, all holding the mark's point (position) and its point along the curve (toward)
  const n = Math.floor(k.geometry.drawRange.count / 6);
  for (let i = 0; i < n; i++) {
    const a = at(k, p[12 * i]!, p[12 * i + 1]!, p[12 * i + 2]!);
    const [x, y] = [a[0]!, a[1]!];
    const b = at(k, t[12 * i]!, t[12 * i + 1]!, t[12 * i + 2]!);
    let [dx, dy] = [b[0]! - x, b[1]! - y];
    const len = Math.hypot(dx, dy);
    [dx, dy] = len < 1e-9 ? [1, 0] : [dx / len, dy / len];
    g.moveTo(x + dy * half, y - dx * half);
    g.lineTo(x - dy * half, y + dx * half);
  }
  g.stroke();
}

function drawObjects(g: CanvasRenderingContext2D, s: Silhouettes, at: At): void {
  for (let i = 0; i < s.count; i++) {
    s.getMatrixAt(i, m);
    const e = m.elements;
    const q = at(s, e[12]!, e[13]!, e[14]!);
    const x = q[0]!;
    const y = q[1]!;
    const q1 = at(s, e[12]! + e[0]! * 0.5, e[13]! + e[1]! * 0.5, e[14]!);
    const x1 = q1[0]!;
    const y1 = q1[1]!;
    if (s.instanceColor) s.getColorAt(i, color);
    else color.set(0x888888);
    g.fillStyle = css(color, s.material.opacity);
    g.beginPath();
    g.arc(x, y, Math.max(2, Math.hypot(x1 - x, y1 - y)), 0, Math.PI * 2);
    g.fill();
  }
}

const tmp = new Vector3();
const m = new Matrix4();
const xy = new Float64Array(2);
const color = new Color();
