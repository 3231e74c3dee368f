import type { Point } from '../../math';
import { Handle, type HandleOptions, type Phase } from '../../scene/marks/handle';
import type { Panel } from '../../scene/panel/panel';
import type { KeysOfKind, ParamSpec, ParamValues } from './schema';
import type { SlideContext } from '../types';

export interface PointHandlesOptions<S extends ParamSpec> extends Pick<
  HandleOptions,
  'min' | 'max' | 'tag' | 'step' | 'axis' | 'describe'
> {
  /** One colour for all, or the colour of point i. */
  color?: string | ((i: number) => string);
  /** The name of point i as the slide says it; default p1, p2, ... (`copy`: which panel). */
  label?: (i: number, copy: number) => string;
  /** A rule for point i alone, applied after the bounds (keep it on a line, snap it). */
  constrain?: (q: number[], i: number) => number[];
  /**
   * The slide's rule for the whole list after point `moved` went to its new place (a Bézier joint
   * carrying its neighbours along); `before` is the list as it was. Default: only that point moves.
   */
  rule?: (next: number[][], moved: number, before: readonly Point[]) => number[][];
  /** Hear the phases of a drag (a snapshot at its start, a verdict at its end). */
  onPhase?: (phase: Phase, i: number) => void;
  /** Which points get a handle (default all); the list's length is fixed by the spec. */
  only?: readonly number[];
  /** Where handle i is drawn, when not at the param's point itself (a point made valid for drawing). */
  at?: (p: ParamValues<S>, i: number) => readonly number[];
  /** Show the handles only in some states (extra end points when the ends are "extra points"). */
  visible?: (p: ParamValues<S>) => boolean;
}

/**
 * One draggable handle per point of a `points` param, bound to it by key, on one panel or on
 * several (the same points drawn twice for a side-by-side comparison): a drag in any copy writes
 * the param, and every copy follows the param whoever changed it (Reset, Undo, the other window).
 * The handles are disposed with their panels.
 */
export function pointHandles<S extends ParamSpec>(
  panels: Panel | readonly Panel[],
  ctx: SlideContext<S>,
  key: KeysOfKind<S, 'points'>,
  opts: PointHandlesOptions<S> = {},
): Handle[] {
  const list: readonly Panel[] = Array.isArray(panels) ? panels : [panels as Panel];
  const read = (): readonly Point[] => ctx.params[key] as readonly Point[];
  const which = opts.only ?? read().map((_, i) => i);
  const handles = list.flatMap((panel, copy) =>
    which.map(
      (i) =>
        new Handle(panel, {
          label: opts.label ? opts.label(i, copy) : `p${i + 1}`,
          get: opts.at ? () => opts.at!(ctx.params, i) : () => read()[i]!,
          min: opts.min,
          max: opts.max,
          color: typeof opts.color === 'function' ? opts.color(i) : opts.color,
          tag: opts.tag,
          step: opts.step,
          axis: opts.axis,
          describe: opts.describe,
          constrain: opts.constrain ? (q) => opts.constrain!(q, i) : undefined,
          onMove: (q, phase) => {
            if (phase === 'start') return opts.onPhase?.('start', i);
            const before = read();
            const next = before.map((o, j) => (j === i ? q : (o as number[])));
            const ruled = opts.rule ? opts.rule(next, i, before) : next;
            ctx.set({ [key]: ruled } as unknown as Partial<ParamValues<S>>, { commit: phase === 'end' });
            if (phase === 'end') opts.onPhase?.('end', i);
          },
        }),
    ),
  );
  const follow = (p: ParamValues<S>): void => {
    const shown = opts.visible ? opts.visible(p) : true;
    for (const h of handles) {
      h.setVisible(shown);
      h.refresh();
    }
  };
  ctx.onParams(follow);
  follow(ctx.params);
  return handles;
}
