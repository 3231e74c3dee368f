import { PerspectiveCamera } from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

/**
 * The camera of a 3-D panel and the orbit controls that turn it (a drag on the panel's empty
 * area; handles stop their own pointer events). No damping, so a still view costs no frames; no
 * panning, so the object of the lecture stays in the middle. `changed` hears every turn.
 */
export function orbitCamera(
  view: HTMLElement,
  opts: {
    camera?: PerspectiveCamera;
    eye?: readonly [number, number, number];
    target?: readonly [number, number, number];
  },
  changed: () => void,
): { camera: PerspectiveCamera; controls: OrbitControls } {
  const camera = opts.camera ?? new PerspectiveCamera(40, 1, 0.01, 100);
  if (!opts.camera) {
    const eye = opts.eye ?? [2.2, 1.6, 2.6];
    camera.position.set(eye[0], eye[1], eye[2]);
  }
  const controls = new OrbitControls(camera, view);
  const t = opts.target ?? [0, 0, 0];
  controls.target.set(t[0], t[1], t[2]);
  controls.enableDamping = false;
  controls.enablePan = false;
  controls.addEventListener('change', changed);
  controls.update();
  return { camera, controls };
}
