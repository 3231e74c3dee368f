import { catmullRomSpline, type CatmullRomSpline } from '../../math';
import { pointHandles } from './point-handles';
import type { Panel } from '../../scene/panel/panel';
import { color } from '../../scene/theme';
import type { KeysOfKind, ParamSpec } from './schema';
import type { SlideContext } from '../types';
import '../../scene/panel/panel.css';
import './arc-keys.css';

/** World rectangle of the path panels (the keys stay inside it). */
export const ARC_BOUNDS = { x: [-2, 2], y: [-1.1, 1.1] } as const;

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
