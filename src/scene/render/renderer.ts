import { WebGLRenderer } from 'three';
import './renderer.css';

/** A rectangle of the window in CSS pixels. */
export interface Box {
  left: number;
  top: number;
  width: number;
  height: number;
}

/**
 * The one WebGL context of the window. Browsers keep only ~16 live contexts per page, so every
 * slide draws through this renderer into one fixed canvas behind the slide DOM; panels are
 * scissored viewports over their HTML boxes (see stage.ts).
 *
 * The canvas covers only the box around the current slide's panels, not the window: without a
 * GPU the compositor redraws every layer in full on every frame, so each canvas pixel costs on
 * each frame, and a full-window canvas alone took the deck from 60 to 30-40 frames a second
 * (BENCHMARKS.md).
 */
export interface SharedRenderer {
  readonly renderer: WebGLRenderer | null;
  readonly canvas: HTMLCanvasElement;
  /** Device pixels per CSS pixel actually used (devicePixelRatio capped at 2). */
  readonly pixelRatio: number;
  /** Place the canvas over `box` (CSS px of the window) with a backing store to match; null hides it. Returns true when it changed. */
  cover(box: Box | null, force?: boolean): boolean;
  onRestore(cb: () => void): () => void;
  /** The context was lost (the GPU process crashed or reset); it may or may not come back. */
  onLost(cb: () => void): () => void;
  readonly lost: boolean;
}

/** The devicePixelRatio, capped at 2: beyond that the fill rate costs more than the eye sees. */
function cappedPixelRatio(dpr: number): number {
  return Number.isFinite(dpr) && dpr > 0 ? Math.min(dpr, 2) : 1;
}

let shared: SharedRenderer | null = null;

export function sharedRenderer(): SharedRenderer {
  if (shared) return shared;
  const canvas = document.createElement('canvas');
  canvas.className = 'gl-canvas';
  canvas.setAttribute('aria-hidden', 'true');
  document.body.prepend(canvas);
  let renderer: WebGLRenderer | null = null;
  // Ask for the context ourselves: where WebGL is off, three.js would log errors; here we just
  // fall back (stage.ts draws still pictures). antialias off: MSAA doubles the frame time in
  // software GL, and the ribbons smooth their own edges.
  const context = canvas.getContext('webgl2', { antialias: false, alpha: true, powerPreference: 'default' });
  if (context) {
    try {
      renderer = new WebGLRenderer({ canvas, context, antialias: false, alpha: true });
      renderer.autoClear = false;
      renderer.setClearColor(0x000000, 0);
    } catch {
      renderer = null;
    }
  }
  if (!renderer) document.documentElement.classList.add('no-webgl');
  const restoreListeners = new Set<() => void>();
  const lostListeners = new Set<() => void>();
  let lost = false;
  canvas.addEventListener('webglcontextlost', (e) => {
    e.preventDefault(); // tells the browser we want the context back
    lost = true;
    for (const cb of lostListeners) cb();
  });
  canvas.addEventListener('webglcontextrestored', () => {
    lost = false;
    for (const cb of restoreListeners) cb();
  });
  let current: Box | null = null;
  let ratio = 1;
  const same = (a: Box | null, b: Box | null): boolean =>
    a === b ||
    (!!a && !!b && a.left === b.left && a.top === b.top && a.width === b.width && a.height === b.height);
  const api: SharedRenderer = {
    renderer,
    canvas,
    get pixelRatio() {
      return ratio;
    },
    get lost() {
      return lost;
    },
    cover(box, force = false) {
      const nr = cappedPixelRatio(window.devicePixelRatio);
      const given = box && box.width >= 1 && box.height >= 1 ? box : null;
      if (!force && nr === ratio && same(given, current)) return false; // every frame: compare, copy nothing
      const next = given ? { ...given } : null;
      ratio = nr;
      current = next;
      const b = next ?? { left: 0, top: 0, width: 1, height: 1 };
      canvas.style.visibility = next ? '' : 'hidden';
      canvas.style.left = `${b.left}px`;
      canvas.style.top = `${b.top}px`;
      if (renderer) {
        renderer.setPixelRatio(ratio);
        renderer.setSize(b.width, b.height, true);
      } else {
        canvas.style.width = `${b.width}px`;
        canvas.style.height = `${b.height}px`;
      }
      return true;
    },
    onRestore(cb) {
      restoreListeners.add(cb);
      return () => restoreListeners.delete(cb);
    },
    onLost(cb) {
      lostListeners.add(cb);
      return () => lostListeners.delete(cb);
    },
  };
  api.cover(null, true);
  shared = api;
  return api;
}
