import type { Scene } from 'three';

/**
 * Give back the GPU buffers and programs of everything in `scene` and empty it. A slide's panels
 * are built anew at every mount, so what a panel leaves behind would pile up in the one shared
 * context as the lecture goes on.
 */
export function disposeScene(scene: Scene): void {
  scene.traverse((o) => {
    const m = o as unknown as { geometry?: { dispose(): void }; material?: { dispose(): void } };
    m.geometry?.dispose();
    m.material?.dispose();
  });
  scene.clear();
}
