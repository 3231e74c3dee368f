import { catmullRomSpline, type CatmullRomSpline } from '../../math';
import { pointHandles } from './point-handles';
import type { Panel } from '../../scene/panel';
import { color } from '../../scene/theme';
import { points, type KeysOfKind, type ParamSpec } from './schema';
import type { SlideContext } from '../types';
import '../../scene/panel.css';
import './arc-keys.css';

/**
 * The path shared by the speed-control slides (now-what … speed-pipeline): a Catmull-Rom spline
 * through five keys spaced very unevenly, so that each segment gets the same quarter of u but
 * lengths from 0.4 to 1.8: equal steps of u are visibly unequal along the curve (|P′| from 1.5 to 8).
 */
const ARC_KEYS: readonly (readonly number[])[] = [
  [-1.7, -0.55],
  [-1.25, 0.25],
  [-0.85, 0.45],
  [0.55, -0.5],
  [1.7, 0.55],
];

/** World rectangle of the path panels (the keys stay inside it). */
export const ARC_BOUNDS = { x: [-2, 2], y: [-1.1, 1.1] } as const;

/** The keys as a slide param (permalinked, draggable). */
export function arcKeysParam(): ReturnType<typeof points> {
  return points(ARC_KEYS, { min: -2, max: 2, minLength: 5, maxLength: 5, label: 'keys' });
}

/** The path through the keys; coincident keys give a zero-length curve, which the math accepts. */
export function arcCurve(keys: readonly (readonly number[])[]): CatmullRomSpline {
  return catmullRomSpline(keys);
}

/** Draggable keys bound to the slide's `keys` param, the same keys shown on every panel given. */
export function keyHandles<S extends ParamSpec>(
  panels: readonly Panel[],
  ctx: SlideContext<S>,
  key: KeysOfKind<S, 'points'>,
): void {
  pointHandles(panels, ctx, key, {
    label: (i, copy) => (panels.length > 1 ? `key ${i + 1} (copy ${copy + 1})` : `key ${i + 1}`),
    min: [-1.9, -1],
    max: [1.9, 1],
    color: color('key'),
    tag: false,
  });
}
