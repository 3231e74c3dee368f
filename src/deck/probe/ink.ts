import type { SharedRenderer, Stage } from '../../scene/host';

/**
 * For the browser tests (probe.ts): how many colours each panel of the slide on screen shows, read
 * back from its pixels right after drawing it (the WebGL buffer is only readable before the frame is
 * shown). A panel that drew only its background shows one colour: blank.
 */
export function panelColours(stage: Stage, shared: SharedRenderer | null): number[] {
  stage.draw();
  shared?.renderer?.setRenderTarget(null); // read the canvas, not a target a part drew into
  const gl = shared?.renderer?.getContext() ?? null;
  const canvas = shared?.canvas;
  const ratio = shared?.pixelRatio ?? 1;
  const left = canvas ? parseFloat(canvas.style.left) || 0 : 0;
  const top = canvas ? parseFloat(canvas.style.top) || 0 : 0;
  return stage.panels.map(inkOf);

  function inkOf(p: Stage['panels'][number]): number {
    const r = p.screenRect();
    const colours = new Set<number | string>();
    const flat = p.view.querySelector<HTMLCanvasElement>('canvas.fallback-2d');
    const N = 24;
    const ROWS = 48;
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
    const x0 = Math.max(0, Math.floor((r.left - left) * ratio));
    const x1 = Math.min(canvas.width, Math.floor((r.left - left + r.width) * ratio));
    if (x1 - x0 < 1) return 0;
    const row = new Uint8Array(4 * (x1 - x0));
    for (let j = 0; j < ROWS && colours.size < 64; j++) {
      const y = Math.floor(canvas.height - (r.top - top + ((j + 0.5) / ROWS) * r.height) * ratio);
      if (y < 0 || y >= canvas.height) continue;
      gl.readPixels(x0, y, x1 - x0, 1, gl.RGBA, gl.UNSIGNED_BYTE, row);
      // Every pixel of the row: a thin curve or a small dot crosses a row, not a grid of points.
      for (let k = 0; k < row.length; k += 4)
        colours.add(row[k]! | (row[k + 1]! << 8) | (row[k + 2]! << 16) | (row[k + 3]! * 0x1000000));
    }
    return colours.size;
  }
}
