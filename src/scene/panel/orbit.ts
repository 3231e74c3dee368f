import { PerspectiveCamera, Vector3 } from 'three';
import type { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

/** A 3-D panel's camera and, once its module has arrived, the orbit controls that turn it. */
export interface Orbit {
  readonly camera: PerspectiveCamera;
  /** null until three's OrbitControls module has loaded (a few ms after the panel is built). */
  readonly controls: OrbitControls | null;
  /** What the camera turns round: the controls' own target once they are attached (the same vector). */
  readonly target: Vector3;
  /** Aim the camera at the target after moving it, and tell the panel (the controls' update once attached). */
  update(): void;
  /** Resolves once the controls are attached (or the orbit was disposed first). */
  readonly ready: Promise<void>;
  dispose(): void;
}

/**
 * Three's OrbitControls module, fetched the first time a panel asks to orbit: only the 3-D slides
 * do, so the other slides' embeds do not download it (4.3 KiB gzip in the entry otherwise).
 */
let loading: Promise<typeof import('three/examples/jsm/controls/OrbitControls.js')> | null = null;
const orbitModule = (): NonNullable<typeof loading> =>
  (loading ??= import('three/examples/jsm/controls/OrbitControls.js'));

/**
 * The camera of a 3-D panel and the orbit controls that turn it (a drag on the panel's empty
 * area; handles stop their own pointer events). No damping, so a still view costs no frames; no
 * panning, so the object of the lecture stays in the middle. `changed` hears every turn.
 *
 * The camera is ready at once (it already looks at the target, as the controls would aim it); the
 * controls follow when their module arrives. A press on the panel before then is not lost: it is
 * handed to the controls as they attach, so a drag begun that early turns the view all the same.
 */
export function orbitCamera(
  view: HTMLElement,
  opts: {
    camera?: PerspectiveCamera;
    eye?: readonly [number, number, number];
    target?: readonly [number, number, number];
  },
  changed: () => void,
): Orbit {
  const camera = opts.camera ?? new PerspectiveCamera(40, 1, 0.01, 100);
  if (!opts.camera) {
    const eye = opts.eye ?? [2.2, 1.6, 2.6];
    camera.position.set(eye[0], eye[1], eye[2]);
  }
  const t = opts.target ?? [0, 0, 0];
  const target = new Vector3(t[0], t[1], t[2]);
  camera.lookAt(target);
  camera.updateMatrixWorld();

  // Pointers pressed on the panel while the module loads, by id (two fingers: a pinch).
  const pressed = new Map<number, PointerEvent>();
  const press = (e: PointerEvent): void => void pressed.set(e.pointerId, e);
  const release = (e: PointerEvent): void => void pressed.delete(e.pointerId);
  const doc = view.ownerDocument;
  view.addEventListener('pointerdown', press);
  doc.addEventListener('pointerup', release);
  doc.addEventListener('pointercancel', release);
  const stopListening = (): void => {
    view.removeEventListener('pointerdown', press);
    doc.removeEventListener('pointerup', release);
    doc.removeEventListener('pointercancel', release);
  };

  let controls: OrbitControls | null = null;
  let disposed = false;
  const ready = orbitModule().then(
    (m) => {
      stopListening();
      if (disposed) return;
      controls = new m.OrbitControls(camera, view);
      // the vector the slide already holds (scene/panel/sphere-fit.ts moves the camera round it)
      controls.target = target;
      controls.enableDamping = false;
      controls.enablePan = false;
      controls.addEventListener('change', changed);
      controls.update();
      // a drag already under way: give the controls its press, as if they had heard it
      for (const e of pressed.values()) view.dispatchEvent(new PointerEvent('pointerdown', e));
      pressed.clear();
    },
    (err: unknown) => {
      stopListening();
      // offline with a new build, say: the view stays as it is, still drawn, not turnable
      console.warn('orbit controls could not be loaded', err);
    },
  );
  return {
    camera,
    get controls() {
      return controls;
    },
    target,
    update() {
      if (controls) return void controls.update();
      camera.lookAt(target);
      camera.updateMatrixWorld();
      changed();
    },
    ready,
    dispose() {
      disposed = true;
      stopListening();
      controls?.dispose();
    },
  };
}
