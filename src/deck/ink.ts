import type { SharedRenderer, Stage } from '../scene/host';

/**
 * For the browser tests (probe.ts): how many colours each panel of the slide on screen shows, read
 * back from its pixels right after drawing it (the WebGL buffer is only readable before the frame is
 * shown). A panel that drew only its background shows one colour: blank.
 */
export function panelColours(stage: Stage, shared: SharedRenderer | null): number[] {
  stage.draw();
  const gl = shared?.renderer?.getContext() ?? null;
  const canvas = shared?.canvas;
  const ratio = shared?.pixelRatio ?? 1;
  const left = canvas ? parseFloat(canvas.style.left) || 0 : 0;
  const top = canvas ? parseFloat(canvas.style.top) || 0 : 0;
  return stage.panels.map((p) => {
    const r = p.screenRect();
    const colours = new Set<string>();
    const flat = p.view.querySelector<HTMLCanvasElement>('canvas.fallback-2d');
    const N = 24;
    if (p.flat || !gl || !canvas) {
      const c = flat?.getContext('2d');
      if (!flat || !c) return 0;
      const d = c.getImageData(0, 0, flat.width, flat.height).data;
      for (let j = 0; j < N; j++)
        for (let i = 0; i < N; i++) {
          const x = Math.floor(((i + 0.5) / N) * flat.width);
          const y = Math.floor(((j + 0.5) / N) * flat.height);
          const k = 4 * (y * flat.width + x);
          colours.add(`${d[k]},${d[k + 1]},${d[k + 2]},${d[k + 3]}`);
        }
      return colours.size;
    }
    // One row of pixels per sampled line: 24 reads, not 576.
    const x0 = Math.max(0, Math.floor((r.left - left) * ratio));
    const x1 = Math.min(canvas.width, Math.floor((r.left - left + r.width) * ratio));
    if (x1 - x0 < 1) return 0;
    const row = new Uint8Array(4 * (x1 - x0));
    for (let j = 0; j < N; j++) {
      const y = Math.floor(canvas.height - (r.top - top + ((j + 0.5) / N) * r.height) * ratio);
      if (y < 0 || y >= canvas.height) continue;
      gl.readPixels(x0, y, x1 - x0, 1, gl.RGBA, gl.UNSIGNED_BYTE, row);
      for (let i = 0; i < N; i++) {
        const k = 4 * Math.floor(((i + 0.5) / N) * (x1 - x0));
        colours.add(`${row[k]},${row[k + 1]},${row[k + 2]},${row[k + 3]}`);
      }
    }
    return colours.size;
  });
}
