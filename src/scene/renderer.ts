import { WebGLRenderer } from 'three';

/**
 * The one WebGL context of the window. Browsers keep only ~16 live contexts per page, so every
 * slide draws through this renderer into one fixed, full-window canvas behind the slide DOM;
 * panels are scissored viewports over their HTML boxes (see stage.ts).
 */
export interface SharedRenderer {
  readonly renderer: WebGLRenderer | null;
  readonly canvas: HTMLCanvasElement;
  /** Device pixels per CSS pixel actually used (devicePixelRatio capped at 2). */
  readonly pixelRatio: number;
  /** Match the backing store to the window; returns true when it changed. */
  syncSize(force?: boolean): boolean;
  onRestore(cb: () => void): () => void;
  readonly lost: boolean;
}

/** The devicePixelRatio, capped at 2: beyond that the fill rate costs more than the eye sees. */
export function cappedPixelRatio(dpr: number): number {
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
  let lost = false;
  canvas.addEventListener('webglcontextlost', (e) => {
    e.preventDefault(); // tells the browser we want the context back
    lost = true;
  });
  canvas.addEventListener('webglcontextrestored', () => {
    lost = false;
    for (const cb of restoreListeners) cb();
  });
  let w = 0;
  let h = 0;
  let ratio = 1;
  const api: SharedRenderer = {
    renderer,
    canvas,
    get pixelRatio() {
      return ratio;
    },
    get lost() {
      return lost;
    },
    syncSize(force = false) {
      const nw = Math.max(1, window.innerWidth);
      const nh = Math.max(1, window.innerHeight);
      const nr = cappedPixelRatio(window.devicePixelRatio);
      if (!force && nw === w && nh === h && nr === ratio) return false;
      w = nw;
      h = nh;
      ratio = nr;
      if (renderer) {
        renderer.setPixelRatio(ratio);
        renderer.setSize(w, h, true);
      }
      return true;
    },
    onRestore(cb) {
      restoreListeners.add(cb);
      return () => restoreListeners.delete(cb);
    },
  };
  api.syncSize();
  shared = api;
  return api;
}
