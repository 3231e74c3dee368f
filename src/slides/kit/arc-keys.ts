import { catmullRomSpline, type CatmullRomSpline } from '../../math';
import { pointHandles } from './point-handles';
import type { Panel } from '../../scene/panel/panel';
import { Plot } from '../../scene/plot/plot';
import type { Stage } from '../../scene/render/stage';
import { color } from '../../scene/theme';
import type { KeysOfKind, ParamSpec } from './schema';
import type { SlideContext } from '../types';
import '../../scene/panel/panel.css';
import './arc-keys.css';
import kitText from './text';

/** World rectangle of the path panels (the keys stay inside it). */
export const ARC_BOUNDS = { x: [-2, 2], y: [-1.1, 1.1] } as const;

/** The top of the |P′(u)| axis: the path's speed per unit u stays under it at the default keys. */
export const SPEED_MAX = 12;

/** The path's speed |P′(u)| over u, the plot under which arc length is the area. */
export function speedPlot(stage: Stage, parent: HTMLElement, caption: string, legend = true): Plot {
  return new Plot(stage, parent, {
    x: [0, 1],
    y: [0, SPEED_MAX],
    xLabel: 'u',
    yLabel: '|P′(u)|',
    caption,
    legend,
  });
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
    label: (i, copy) => (panels.length > 1 ? kitText.keyCopy(i + 1, copy + 1) : kitText.key(i + 1)),
    min: [-1.9, -1],
    max: [1.9, 1],
    color: color('key'),
    tag: false,
  });
}
