import type { BufferGeometry, Camera, InstancedMesh, Object3D, Points, WebGLRenderer } from 'three';
import { setViewportUniforms } from '../panel/viewport';

/**
 * Run `draw` with every object of `root` shown and none empty: hidden objects visible, empty draw
 * ranges given one primitive, empty instanced meshes one instance; then put every one back as it
 * was. Panel.warm draws a panel this way once, so that each program has been drawn before the
 * student first needs it (see there).
 */
export function everythingDrawn(root: Object3D, draw: () => void): void {
  const restore: (() => void)[] = [];
  root.traverse((o) => {
    if (!o.visible) {
      o.visible = true;
      restore.push(() => (o.visible = false));
    }
    const g = (o as { geometry?: BufferGeometry }).geometry;
    if (g && g.drawRange.count === 0) {
      g.drawRange.count = (o as Points).isPoints ? 1 : 3;
      restore.push(() => (g.drawRange.count = 0));
    }
    const im = o as InstancedMesh;
    if (im.isInstancedMesh && im.count === 0) {
      im.count = 1;
      restore.push(() => (im.count = 0));
    }
  });
  try {
    draw();
  } finally {
    for (const r of restore) r();
  }
}

/** Draw every object of `scene` (everythingDrawn) into the canvas's first pixel; the caller clears it. */
export function drawIntoOnePixel(renderer: WebGLRenderer, scene: Object3D, camera: Camera): void {
  everythingDrawn(scene, () => {
    renderer.setViewport(0, 0, 1, 1);
    renderer.setScissor(0, 0, 1, 1);
    renderer.setScissorTest(true);
    setViewportUniforms(1, 1, renderer.getPixelRatio());
    renderer.render(scene, camera);
  });
}
