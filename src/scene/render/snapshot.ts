import { drawFallback } from './fallback-2d';
import type { Panel } from '../panel/panel';
import type { SharedRenderer } from './renderer';

/**
 * Draw each panel and leave a picture of it in its box (an `img.panel-snapshot`), since a printed
 * page (or an overview thumbnail) has no live canvas behind it. A flat panel gives its Canvas 2D
 * picture; the others are drawn one at a time through the shared renderer at `pixelRatio` pixels
 * per CSS pixel. Afterwards the shared canvas is handed back uncovered (the caller redraws).
 */
export function snapshotPanels(shared: SharedRenderer, panels: readonly Panel[], pixelRatio: number): void {
  const r = shared.renderer;
  if (!r) return;
  for (const p of panels) {
    let src: string;
    if (p.flat) {
      p.fit(); // its size is otherwise learnt from a resize observer, which may not have run yet
      drawFallback(p);
      src = p.view.querySelector<HTMLCanvasElement>('canvas.fallback-2d')?.toDataURL('image/png') ?? '';
    } else {
      const w = Math.max(1, Math.round(p.view.clientWidth));
      const h = Math.max(1, Math.round(p.view.clientHeight));
      r.setPixelRatio(pixelRatio);
      r.setSize(w, h, false);
      p.drawAt(r, 0, 0, w, h);
      src = shared.canvas.toDataURL('image/png');
    }
    const img = document.createElement('img');
    img.className = 'panel-snapshot';
    img.alt = p.view.getAttribute('aria-label') ?? '';
    img.src = src;
    p.view.prepend(img);
  }
  shared.cover(null, true);
}
