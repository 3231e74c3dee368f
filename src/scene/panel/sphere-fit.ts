import type { PerspectiveCamera } from 'three';
import type { Panel } from './panel';

/**
 * How far from its centre a perspective camera must stand for a sphere of `radius` to just fit
 * its view: the sphere subtends asin(r / d) either side of the view axis, and that must be within
 * the narrower of the two half fields of view (vertical `fovDeg`; horizontal from the aspect w / h).
 */
export function sphereDistance(radius: number, fovDeg: number, aspect: number): number {
  if (!(radius > 0) || !(fovDeg > 0 && fovDeg < 180) || !(aspect > 0)) {
    throw new RangeError(
      `sphereDistance: radius (${radius}) and aspect (${aspect}) must be > 0 and fovDeg (${fovDeg}) in (0, 180)`,
    );
  }
  const halfV = (fovDeg * Math.PI) / 360;
  const halfH = Math.atan(Math.tan(halfV) * aspect);
  return radius / Math.sin(Math.min(halfV, halfH));
}

/** The farthest of `points` from `centre` (0 for none): the radius of the sphere round `centre` that holds them. */
export function farthest(points: Iterable<readonly number[]>, centre: readonly number[] = [0, 0, 0]): number {
  let r = 0;
  for (const p of points) r = Math.max(r, Math.hypot(...centre.map((c, k) => (p[k] ?? 0) - c)));
  return r;
}

/** The reflowing layout (a phone, a narrow frame): a class on the root (deck/layout/reflow.ts, the study view). */
const reflowed = (): boolean => document.documentElement.classList.contains('layout-reflow');

/**
 * Fit a 3-D panel's camera to a sphere round its orbit target while `active()` (by default: in the
 * reflowing layout, where a panel takes the column's shape and the eye chosen for the projector
 * leaves the scene small). The camera keeps its direction, so an orbit is kept; only its distance
 * changes, when the panel's size or the layout changes or on `refit()`. Elsewhere the camera
 * stays exactly where the slide put it (or goes back there after a fit).
 */
export function fitToSphere(
  panel: Panel,
  radius: () => number,
  active: () => boolean = reflowed,
): { refit(): void } {
  const camera = panel.camera as PerspectiveCamera;
  // the orbit's target and update(), there before its controls have loaded (scene/panel/orbit.ts)
  const controls = panel.orbit;
  if (!controls || !('fov' in camera)) return { refit() {} };
  const given = camera.position.distanceTo(controls.target);
  let fitted = false;
  let seen = '';
  const place = (d: number): void => {
    const offset = camera.position.clone().sub(controls.target);
    if (Math.abs(offset.length() - d) < 1e-9) return;
    camera.position.copy(controls.target).add(offset.setLength(d));
    controls.update(); // tells the panel (overlay, redraw) through the orbit's change event
  };
  const refit = (): void => {
    const { width, height } = panel.layoutSize();
    const on = active();
    seen = `${width}x${height} ${on}`;
    if (on) {
      fitted = true;
      place(sphereDistance(radius(), camera.fov, width / height));
    } else if (fitted) {
      fitted = false;
      place(given);
    }
  };
  // a layout event is also an orbit's: refit only when the box or the layout changed
  panel.onLayout(() => {
    const { width, height } = panel.layoutSize();
    if (`${width}x${height} ${active()}` !== seen) refit();
  });
  refit();
  return { refit };
}
