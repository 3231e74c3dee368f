import { Handle } from '../../scene/marks/handle';
import type { Plot } from '../../scene/plot/plot';
import type { KeysOfKind, NumberField, ParamSpec, ParamValues } from './schema';
import type { SlideContext } from '../types';
import kitText from './text';

/**
 * Draggable knots on a plot's (linear) time axis, one per number param (`['t1', 't2']`,
 * `['k1', 'k2']`), bound by key: each slides along t at the height `y(params)` gives it, moves in
 * the param's own steps, and follows the param. Ordered pairs stay ordered because the spec says
 * so (`num(..., { atLeast: 't1' })`): the knot dragged past the other pushes it along.
 */
export function knotHandles<S extends ParamSpec>(
  plot: Plot,
  ctx: SlideContext<S>,
  keys: readonly KeysOfKind<S, 'number'>[],
  opts: {
    color: string;
    /**
     * Height of knot `key` on the plot (in the plot's y units), derived from the state itself: the
     * knots follow the state before the slide's own update has run.
     */
    y: (p: ParamValues<S>, key: string) => number;
    describe?: (key: string, t: number) => string;
  },
): Handle[] {
  const handles = keys.map((key) => {
    const field = ctx.spec[key] as NumberField;
    return new Handle(plot.panel, {
      label: key,
      // Where the knot sits on the plot is derived from the state; only its t is the state's.
      get: () => plot.world(ctx.params[key] as number, opts.y(ctx.params, key)),
      axis: 0,
      min: [field.min, -Infinity],
      max: [field.max, Infinity],
      step: field.step ?? (field.max - field.min) / 100,
      color: opts.color,
      describe: (p) => (opts.describe ? opts.describe(key, p[0]!) : kitText.knotAt(key, p[0]!.toFixed(2))),
      onMove: (p, phase) => {
        if (phase !== 'start')
          ctx.set({ [key]: p[0]! } as unknown as Partial<ParamValues<S>>, { commit: phase === 'end' });
      },
    });
  });
  ctx.onParams(() => handles.forEach((h) => h.refresh()));
  return handles;
}
