import type { Point } from '../../math';
import { Handle, type HandleOptions } from '../../scene/handle';
import type { Panel } from '../../scene/panel';

export interface PointHandlesOptions extends Pick<HandleOptions, 'min' | 'max' | 'tag' | 'step' | 'axis'> {
  /** One colour for all, or the colour of point i. */
  color?: string | ((i: number) => string);
  /** The name of point i as the slide says it; default p1, p2, ... */
  label?: (i: number, copy: number) => string;
  /** A further rule for point i (applied after the bounds). */
  constrain?: (q: number[], i: number) => number[];
}

/**
 * One draggable handle per point of a `points` param, on one or several panels (the same points
 * drawn twice for a side-by-side comparison): a drag in any copy writes the param, and `sync()`
 * puts every copy back on the param after it changed from elsewhere (Reset, Undo, the other window).
 */
export function pointHandles(
  panels: Panel | readonly Panel[],
  get: () => readonly Point[],
  set: (points: number[][], commit: boolean) => void,
  opts: PointHandlesOptions = {},
): { handles: Handle[]; sync(): void; dispose(): void } {
  const list = Array.isArray(panels) ? (panels as readonly Panel[]) : [panels as Panel];
  const n = get().length;
  const handles = list.flatMap((panel, copy) =>
    get().map(
      (p, i) =>
        new Handle(panel, {
          label: opts.label ? opts.label(i, copy) : `p${i + 1}`,
          position: p,
          min: opts.min,
          max: opts.max,
          color: typeof opts.color === 'function' ? opts.color(i) : opts.color,
          tag: opts.tag,
          step: opts.step,
          axis: opts.axis,
          constrain: opts.constrain ? (q) => opts.constrain!(q, i) : undefined,
          onMove: (q, phase) => set(get().map((o, j) => (j === i ? q : [...o])), phase === 'end'),
        }),
    ),
  );
  return {
    handles,
    sync: () => handles.forEach((h, k) => h.set(get()[k % n]!)),
    dispose: () => handles.forEach((h) => h.dispose()),
  };
}
